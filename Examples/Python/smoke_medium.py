#!/usr/bin/env python3
"""Smoke as the participating medium, from Python: a plume's density grid (an OpenVDB fog
volume read with vtkOpenVDBReader) stretched over a block of buildings, which cast shafts
through it under a low sun. The medium is the density times an extinction, the buildings'
shadows cut it, and the smoke dims the light it lets through (DensityMode VOLUME).

    eval "$(./pss env)"            # Debian's VTK 9.1 and our package on PYTHONPATH
    /usr/bin/python3 Examples/Python/smoke_medium.py --output smoke.png

Without a file, the project's Data/plume.vdb (a procedural smoke plume).
"""
import argparse
import os

from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkPlaneSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper,
                                         vtkRenderWindow, vtkWindowToImageFilter)
from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLRenderer, vtkRenderStepsPass

from prefilteredscattering import vtkOpenVDBReader, vtkRayMarchedScatteringPass

LOWER, UPPER = (-8.0, 0.0, -7.0), (8.0, 4.0, 6.0)
DEFAULT_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "plume.vdb")


def read_density(path):
    """The file's first float grid as vtkImageData (its active scalars)."""
    reader = vtkOpenVDBReader()
    reader.SetFileName(path)
    reader.UpdateInformation()
    first = reader.GetFirstScalarGrid()
    if first < 0:
        raise SystemExit("%s: no float grid" % path)
    reader.GetGridSelection().DisableAllArrays()
    reader.GetGridSelection().EnableArray(reader.GetGridName(first))
    reader.Update()
    return reader.GetOutput()


def fit_upside_down(image, lower, upper):
    """Places the grid's points over the box [lower, upper], upside down (its direction matrix
    turns +y down), as any vtkImageData is placed: the medium reads its origin, spacing and
    direction. The plume's dense cap becomes a smoke layer on the ground."""
    dims = image.GetDimensions()
    extent = image.GetExtent()
    spacing = [(upper[i] - lower[i]) / max(dims[i] - 1, 1) for i in range(3)]
    image.SetSpacing(spacing)
    image.SetDirectionMatrix(1, 0, 0, 0, -1, 0, 0, 0, 1)
    image.SetOrigin(lower[0] - extent[0] * spacing[0], upper[1] + extent[2] * spacing[1],
                    lower[2] - extent[4] * spacing[2])


def add_box(renderer, center, size, color):
    cube = vtkCubeSource()
    cube.SetCenter(center)
    cube.SetXLength(size[0])
    cube.SetYLength(size[1])
    cube.SetZLength(size[2])
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(cube.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(color)
    actor.GetProperty().SetAmbient(0.3)  # the faces the sun does not reach stay readable
    renderer.AddActor(actor)


def build_city(renderer):
    """A floor and a grid of buildings of several heights; the gaps between them let the sun
    through in slabs."""
    floor = vtkPlaneSource()
    floor.SetOrigin(-12, 0, -12)
    floor.SetPoint1(12, 0, -12)
    floor.SetPoint2(-12, 0, 12)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(floor.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(0.5, 0.48, 0.45)
    renderer.AddActor(actor)
    heights = [[3.5, 5.4, 2.6, 4.5], [4.8, 2.2, 6.0, 3.2], [2.9, 4.2, 3.5, 5.1]]
    for row, line in enumerate(heights):
        for column, height in enumerate(line):
            x = -3.3 + 2.2 * column
            z = -3.5 + 2.2 * row
            add_box(renderer, (x, 0.5 * height, z), (1.4, height, 1.4), (0.78, 0.74, 0.68))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("file", nargs="?", default=DEFAULT_FILE)
    parser.add_argument("--output", default="smoke.png")
    parser.add_argument("--size", type=int, nargs=2, default=(960, 540))
    parser.add_argument("--extinction", type=float, default=1.2,
                        help="sigma_t per world unit where the density is 1 (default 1.2)")
    parser.add_argument("--steps", type=int, default=256, help="the ray march's steps (default 256)")
    parser.add_argument("--haze", type=float, default=0.003,
                        help="the density around the grid (default 0.003)")
    args = parser.parse_args()

    density = read_density(args.file)
    # The plume, a column 2 units wide, stretched over the whole block and turned over.
    fit_upside_down(density, LOWER, UPPER)

    renderer = vtkOpenGLRenderer()
    renderer.SetBackground(0.08, 0.09, 0.12)
    build_city(renderer)
    renderer.AutomaticLightCreationOff()
    sun = vtkLight()
    sun.SetLightTypeToSceneLight()
    sun.PositionalOff()
    sun.SetPosition(-0.9, 0.25, -0.35)  # low, from the left and behind: the buildings' shadows
    #                                   # cut the smoke into slabs
    sun.SetFocalPoint(0, 0, 0)
    sun.SetIntensity(1.2)
    sun.SetColor(1.0, 0.9, 0.75)
    renderer.AddLight(sun)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(2.0, 4.0, 12.5)
    camera.SetFocalPoint(0.0, 1.5, 0.0)
    camera.SetViewAngle(45)
    renderer.ResetCameraClippingRange()

    scattering = vtkRayMarchedScatteringPass()
    scattering.SetStepCount(args.steps)
    medium = scattering.GetMedium()
    medium.SetExtinctionModeToAbsolute()
    medium.SetExtinction(args.extinction)
    medium.SetOutsideDensity(args.haze)  # a faint haze around the smoke
    medium.SetDensityModeToVolume()
    medium.SetDensityVolume(density)
    medium.SetAnisotropy(0.4)  # smoke scatters forwards: brightest looking into the sun
    scattering.SetDelegatePass(vtkRenderStepsPass())
    renderer.SetPass(scattering)

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*args.size)
    window.AddRenderer(renderer)
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(args.output)
    writer.Write()
    dims = density.GetDimensions()
    print("wrote %s (the density of %s, %d x %d x %d points, as the medium)"
          % (args.output, os.path.basename(args.file), dims[0], dims[1], dims[2]))


if __name__ == "__main__":
    main()
