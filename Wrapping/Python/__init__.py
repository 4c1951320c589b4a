"""Prefiltered single scattering (Klehm, Seidel, Eisemann 2014) for VTK: god rays as render passes.

    from vtkmodules.vtkRenderingOpenGL2 import vtkRenderStepsPass
    from prefilteredscattering import vtkPrefilteredScatteringPass

    scattering = vtkPrefilteredScatteringPass()
    scattering.SetDelegatePass(vtkRenderStepsPass())
    scattering.GetMedium().SetOpticalDepth(1.0)   # along the longest view ray: any unit
    renderer.SetPass(scattering)

Every class of the C++ modules is here: the passes (vtkPrefilteredScatteringPass,
vtkRayMarchedScatteringPass, their base vtkScatteringPass, vtkScatteringCapturePass), the
medium they render (vtkScatteringMedium) and the
image helpers (vtkScatteringImageIO, vtkScatteringImageMetrics) and the OpenVDB reader
(vtkOpenVDBReader).
"""

# The passes need VTK's OpenGL implementation registered, as any VTK rendering script does.
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401

from .pssRenderingScattering import *  # noqa: F401,F403
from .pssFiltersScattering import *  # noqa: F401,F403
from .pssIOOpenVDB import *  # noqa: F401,F403
