#!/usr/bin/env python3
"""God rays in a VTK scene from Python: spheres over a floor, lit by a directional light
through a thin haze, rendered offscreen and saved as a PNG.

    eval "$(./pss env)"            # Debian's VTK 9.1 and our package on PYTHONPATH
    /usr/bin/python3 Examples/Python/god_rays.py --output god_rays.png
"""
import argparse

from vtkmodules.vtkFiltersSources import vtkPlaneSource, vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper,
                                         vtkRenderWindow, vtkWindowToImageFilter)
from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLRenderer, vtkRenderStepsPass

from prefilteredscattering import vtkPrefilteredScatteringPass


def build_scene(renderer):
    """Spheres over a floor and one directional scene light (the one that scatters)."""
    def add(source, color):
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(source.GetOutputPort())
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(color)
        renderer.AddActor(actor)

    for center, radius in (((0, 1, 0), 1.0), ((-2.6, 0.7, 1.2), 0.7), ((2.4, 0.8, -1.0), 0.8)):
        sphere = vtkSphereSource()
        sphere.SetCenter(center)
        sphere.SetRadius(radius)
        sphere.SetThetaResolution(48)
        sphere.SetPhiResolution(24)
        add(sphere, (0.8, 0.3, 0.25))
    floor = vtkPlaneSource()
    floor.SetOrigin(-15, 0, -15)
    floor.SetPoint1(15, 0, -15)
    floor.SetPoint2(-15, 0, 15)
    add(floor, (0.55, 0.52, 0.48))

    renderer.AutomaticLightCreationOff()
    sun = vtkLight()
    sun.SetLightTypeToSceneLight()
    sun.PositionalOff()
    sun.SetPosition(-0.5, 0.6, -0.62)  # the light travels from here towards the focal point:
    #                                  # towards the camera, so the spheres cast shafts at it
    sun.SetFocalPoint(0, 0, 0)
    renderer.AddLight(sun)

    camera = renderer.GetActiveCamera()
    camera.SetPosition(0, 4, 11)
    camera.SetFocalPoint(0, 1, 0)
    camera.SetViewAngle(40)
    renderer.ResetCameraClippingRange()


def add_god_rays(renderer, optical_depth=None, extinction=None):
    """The pass renders the scene with VTK's usual steps, then adds the scattered light.
    By default the medium is relative to the scene (OpticalDepth 1 along the longest view ray
    through it); pass extinction (per world unit) for an absolute medium."""
    scattering = vtkPrefilteredScatteringPass()
    scattering.SetDelegatePass(vtkRenderStepsPass())
    if extinction is not None:
        scattering.GetMedium().SetExtinctionModeToAbsolute()
        scattering.GetMedium().SetExtinction(extinction)
    elif optical_depth is not None:
        scattering.GetMedium().SetOpticalDepth(optical_depth)
    renderer.SetPass(scattering)
    return scattering


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="god_rays.png")
    parser.add_argument("--size", type=int, nargs=2, default=(960, 540))
    parser.add_argument("--optical-depth", type=float, default=None,
                        help="the medium relative to the scene (default: the pass's, 1)")
    parser.add_argument("--extinction", type=float, default=None,
                        help="the medium per world unit instead (absolute mode)")
    args = parser.parse_args()

    renderer = vtkOpenGLRenderer()
    renderer.SetBackground(0.02, 0.02, 0.03)
    build_scene(renderer)
    add_god_rays(renderer, args.optical_depth, args.extinction)
    window = vtkRenderWindow()
    window.SetSize(*args.size)
    window.SetOffScreenRendering(True)
    window.AddRenderer(renderer)
    window.Render()

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetFileName(args.output)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print(args.output)


if __name__ == "__main__":
    main()
