"""Renders the scenes of the parallel test in Render View (Light Scattering) and
saves one image per case, the same script in serial pvbatch, under mpiexec pvbatch --mpi and as
a client of an MPI pvserver; TestPluginParallel.py compares the images.

    ParallelScene.py --plugin LightScattering.so --data-dir DIR --output-prefix PREFIX [--url cs://HOST:PORT]

Cases (PREFIX-CASE.png, 320 x 180):
- wavelet, wavelet-raymarch: Wavelet's contour at 150 over a plane (Wavelet is split over the
  ranks by extent), the view's defaults (the medium relative to the scene), both methods;
- wavelet-absolute: the same with a user's medium, Extinction 0.004 and ScatteringScale 3;
- wavelet-height-fog: the same in a height fog (DensityMode 1, its base at the data's bottom);
- wavelet-scattering-only: the in-scattered light alone (ScatteringOnly, ScatteringScale 12),
  which IceT's 8-bit colour does not enter: the shafts, where a rank's pieces missing from the
  light's map show;
- reader: Data/porous_scaffold.vtk through RedistributeDataSet, its contour at 0, over a plane;
- white, light-coloured, hdr: the contour and the plane white at the defaults, the contour
  0.9/0.5/0.3 in Extinction 0.004 and ScatteringScale 3, and a sun of intensity 2.5 at the
  view's medium;
- floor: the contour 0.9/0.5/0.3 over a horizontal white plane lit from above, in Extinction
  0.004 and ScatteringScale 3;
- volume: Wavelet as a volume over a white plane.
Prints the number of server processes and the mean frame time of each case (also appended to
PREFIX-timing.txt).
"""
import argparse
import os
import time

from paraview.simple import *  # noqa: F401,F403
from paraview import servermanager

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data-dir", required=True)
parser.add_argument("--output-prefix", required=True)
parser.add_argument("--url")
parser.add_argument("--frames", type=int, default=3)
args = parser.parse_args()
if args.url:
    Connect(args.url.split("://")[1].split(":")[0], int(args.url.rsplit(":", 1)[1]))
    LoadPlugin(args.plugin, remote=True, ns=globals())
    # Render on the server ranks (IceT), never the small geometry on the client.
    GetSettingsProxy("RenderViewSettings").RemoteRenderThreshold = 0
LoadPlugin(args.plugin, remote=False, ns=globals())
W, H = 320, 180
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
print("server processes: %d" % ranks, flush=True)


def render(view, name, size=(W, H)):
    """Saves the case's image; times frames after it (the camera turned a little each frame,
    so that the light's maps are remade, then turned back)."""
    Render(view)
    SaveScreenshot("%s-%s.png" % (args.output_prefix, name), view, ImageResolution=list(size))
    camera = view.GetActiveCamera()
    start = time.time()
    for i in range(args.frames):
        camera.Azimuth(0.5 if i % 2 == 0 else -0.5)
        Render(view)
    line = "%s: %.1f ms per frame on %d rank(s)" % (name, 1000.0 * (time.time() - start) / args.frames, ranks)
    print(line, flush=True)
    with open(args.output_prefix + "-timing.txt", "a") as f:
        f.write(line + "\n")


def scene(sources, color=(0.4, 0.4, 0.4)):
    """A view of @p sources in @p color (None: ParaView's default, white)."""
    view = CreateView("LightScatteringRenderView")
    view.ViewSize = [W, H]
    view.OrientationAxesVisibility = 0
    for s in sources:
        display = Show(s, view)
        if color is not None:
            display.DiffuseColor = list(color)
    view.ResetCamera()
    view.CameraPosition = [35, 45, 70]
    view.CameraFocalPoint = [0, 0, -4]
    view.CameraViewUp = [0, 1, 0]
    view.ResetCamera()
    return view


wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
plane = Plane(Origin=[-30, -30, -12], Point1=[30, -30, -12], Point2=[-30, 30, -12])
# The same medium over a floor lit from above (a user's first scene): the floor shades past 1
# where the sun and the light kit meet.
floor = Plane(Origin=[-30, -12, -30], Point1=[30, -12, -30], Point2=[-30, -12, 30])
view = scene([contour, floor], color=None)
GetDisplayProperties(contour, view).DiffuseColor = [0.9, 0.5, 0.3]
view.ExtinctionMode = 1
view.Extinction = 0.004
view.ScatteringScale = 3
view.SunDirection = [0.2, -1, -0.3]
# At 480x270, as the first view, IceT leaves a scissor box over part of the floor that the
# restored colour must ignore (later or at 320x180 it did not; measured without the fix: 0.89
# levels mean, 34 at the 99th percentile).
view.ViewSize = [480, 270]
view.ResetCamera()
render(view, "floor", (480, 270))
Delete(view)
del view

view = scene([contour, plane])
render(view, "wavelet")
view.ScatteringMethod = 1
render(view, "wavelet-raymarch")
view.ScatteringMethod = 2
render(view, "wavelet-minmax")
view.ScatteringMethod = 0
view.ExtinctionMode = 1
view.Extinction = 0.004
view.ScatteringScale = 3
render(view, "wavelet-absolute")
view.ScatteringOnly = 1
view.ScatteringScale = 12
render(view, "wavelet-scattering-only")
view.ScatteringOnly = 0
# Height fog at its default scale height (a quarter of the data's height), its base at the
# data's bottom (y = -10).
view.ScatteringScale = 3
view.DensityMode = 1
view.HeightFogBase = -10
render(view, "wavelet-height-fog")
view.DensityMode = 0
Delete(view)
del view

reader = LegacyVTKReader(FileNames=[os.path.join(args.data_dir, "porous_scaffold.vtk")])
redistributed = RedistributeDataSet(Input=reader)
surface = Contour(Input=redistributed, ContourBy=["POINTS", reader.PointData.keys()[0]], Isosurfaces=[0.0])
floor = Plane(Origin=[-2, -1, -2], Point1=[6, -1, -2], Point2=[-2, -1, 6])
view = scene([surface, floor])
view.SunDirection = [-0.2, -0.9, -0.35]
render(view, "reader")
view.OpticalDepth = 0
render(view, "reader-vacuum")
Delete(view)
del view

# Bright surfaces: white at the defaults, light-coloured data in that user's medium, and a sun
# 2.5 times as bright (surfaces shaded to about 2.5). IceT reads colour in 8 bits: without the
# colour range pass (vtkScatteringColorRangePass) these clamp to 1 before the medium
# attenuates them, where serial attenuates their full value.
view = scene([contour, plane], color=None)
render(view, "white")
view.ExtinctionMode = 1
view.Extinction = 0.004
view.ScatteringScale = 3
GetDisplayProperties(contour, view).DiffuseColor = [0.9, 0.5, 0.3]
render(view, "light-coloured")
view.ExtinctionMode = 0
view.ScatteringScale = 1
view.SunIntensity = 2.5
render(view, "hdr")
Delete(view)
del view


# A volume over a white plane (ordered compositing: IceT blends the ranks' images and
# composites no depth, so the pass sees no surface behind the volume; docs/parallel.md).
view = scene([plane], color=None)
volume = Show(wavelet, view)
volume.SetRepresentationType("Volume")
ColorBy(volume, ("POINTS", "RTData"))
view.ResetCamera()
render(view, "volume")
print("ParallelScene done", flush=True)
