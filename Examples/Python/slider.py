#!/usr/bin/env python3
"""Drive the medium interactively: sliders for the extinction and the anisotropy of the
scattering pass, in a window (close it or press q to quit).

    eval "$(./pss env)"
    /usr/bin/python3 Examples/Python/slider.py
    /usr/bin/python3 Examples/Python/slider.py --frames 3   # no interaction: three slider
                                                            # positions, then exit (tests)
"""
import argparse

from vtkmodules.vtkInteractionWidgets import vtkSliderRepresentation2D, vtkSliderWidget
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderWindowInteractor
from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLRenderer
import vtkmodules.vtkInteractionStyle  # noqa: F401  (the default interactor style)
import vtkmodules.vtkRenderingFreeType  # noqa: F401  (slider labels)

from god_rays import add_god_rays, build_scene


def make_slider(interactor, title, minimum, maximum, value, y, on_change):
    """A slider along the bottom of the window that calls on_change(value)."""
    rep = vtkSliderRepresentation2D()
    rep.SetMinimumValue(minimum)
    rep.SetMaximumValue(maximum)
    rep.SetValue(value)
    rep.SetTitleText(title)
    rep.GetPoint1Coordinate().SetCoordinateSystemToNormalizedDisplay()
    rep.GetPoint1Coordinate().SetValue(0.1, y)
    rep.GetPoint2Coordinate().SetCoordinateSystemToNormalizedDisplay()
    rep.GetPoint2Coordinate().SetValue(0.5, y)
    widget = vtkSliderWidget()
    widget.SetInteractor(interactor)
    widget.SetRepresentation(rep)
    widget.SetAnimationModeToAnimate()
    widget.AddObserver("InteractionEvent",
                       lambda w, _: on_change(w.GetRepresentation().GetValue()))
    widget.EnabledOn()
    return widget


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=0,
                        help="render this many slider positions offscreen and exit")
    args = parser.parse_args()

    renderer = vtkOpenGLRenderer()
    renderer.SetBackground(0.02, 0.02, 0.03)
    build_scene(renderer)
    scattering = add_god_rays(renderer)
    window = vtkRenderWindow()
    window.SetSize(960, 540)
    window.SetWindowName("god rays")
    window.SetOffScreenRendering(args.frames > 0)
    window.AddRenderer(renderer)
    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)

    def set_extinction(value):
        scattering.GetMedium().SetExtinctionModeToAbsolute()
        scattering.GetMedium().SetExtinction(value)
        window.Render()

    def set_anisotropy(value):
        scattering.GetMedium().SetAnisotropy(value)
        window.Render()

    sliders = [make_slider(interactor, "extinction", 0.0, 0.3, scattering.GetMedium().GetExtinction(), 0.1,
                           set_extinction),
               make_slider(interactor, "anisotropy g", -0.9, 0.9, scattering.GetMedium().GetAnisotropy(), 0.22,
                           set_anisotropy)]
    if args.frames:
        window.Render()
        for i in range(args.frames):
            value = 0.3 * (i + 1) / args.frames
            sliders[0].GetRepresentation().SetValue(value)
            sliders[0].InvokeEvent("InteractionEvent")
            print("extinction %.3f: scattered %s" % (scattering.GetMedium().GetExtinction(),
                                                     scattering.GetLastFrame().GetScattered()))
        return
    interactor.Initialize()
    window.Render()
    interactor.Start()


if __name__ == "__main__":
    main()
