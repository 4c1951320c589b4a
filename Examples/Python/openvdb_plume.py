#!/usr/bin/env python3
"""An OpenVDB volume casting god rays, from Python: a .vdb file's scalar grid read with
vtkOpenVDBReader, its isosurface (or the grid as a volume) over a floor, lit from behind through
a haze, rendered offscreen and saved as a PNG.

    eval "$(./pss env)"            # Debian's VTK 9.1 and our package on PYTHONPATH
    /usr/bin/python3 Examples/Python/openvdb_plume.py --output plume.png [--volume] [FILE.vdb]

Without a file, the project's Data/plume.vdb (a procedural smoke plume).
"""
import argparse
import os

from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D
from vtkmodules.vtkFiltersSources import vtkPlaneSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkLight,
                                         vtkPolyDataMapper, vtkRenderWindow, vtkVolume,
                                         vtkVolumeProperty, vtkWindowToImageFilter)
from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLRenderer, vtkRenderStepsPass
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

from prefilteredscattering import vtkOpenVDBReader, vtkPrefilteredScatteringPass

DEFAULT_FILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "plume.vdb")


def read_grid(path):
    """The file's first float grid as vtkImageData, and the grids the file holds."""
    reader = vtkOpenVDBReader()
    reader.SetFileName(path)
    reader.UpdateInformation()
    grids = [(reader.GetGridName(i), reader.GetGridType(i), reader.GetGridClass(i))
             for i in range(reader.GetNumberOfGrids())]
    first = reader.GetFirstScalarGrid()
    if first < 0:
        raise SystemExit("%s: no float grid (grids: %s)" % (path, grids))
    selection = reader.GetGridSelection()
    selection.DisableAllArrays()
    selection.EnableArray(reader.GetGridName(first))
    reader.Update()
    return reader.GetOutput(), grids, reader.GetGridClass(first)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("file", nargs="?", default=DEFAULT_FILE)
    parser.add_argument("--output", default="plume.png")
    parser.add_argument("--size", type=int, nargs=2, default=(960, 540))
    parser.add_argument("--volume", action="store_true", help="a GPU volume, not the isosurface")
    args = parser.parse_args()

    image, grids, grid_class = read_grid(args.file)
    print("grids:", grids)
    low, high = image.GetPointData().GetScalars().GetRange()
    iso = 0.0 if grid_class == "level set" else low + 0.25 * (high - low)

    renderer = vtkOpenGLRenderer()
    if args.volume:
        # Opacity 1/2 at the iso: in the threshold mode the volume casts the isosurface's
        # shadow (the medium's VolumeShadowThreshold, 0.5 of the largest opacity); graded, the
        # default, it casts its transmittance's, nearly the same for a volume this opaque.
        opacity = vtkPiecewiseFunction()
        opacity.AddPoint(iso - 0.05 * (high - low), 0.0)
        opacity.AddPoint(iso + 0.05 * (high - low), 1.0)
        color = vtkColorTransferFunction()
        color.AddRGBPoint(low, 0.92, 0.92, 0.95)
        prop = vtkVolumeProperty()
        prop.SetScalarOpacity(opacity)
        prop.SetColor(color)
        prop.ShadeOn()
        prop.SetInterpolationTypeToLinear()
        mapper = vtkOpenGLGPUVolumeRayCastMapper()
        mapper.SetInputData(image)
        volume = vtkVolume()
        volume.SetMapper(mapper)
        volume.SetProperty(prop)
        renderer.AddVolume(volume)
    else:
        surface = vtkFlyingEdges3D()
        surface.SetInputData(image)
        surface.SetValue(0, iso)
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(surface.GetOutputPort())
        mapper.ScalarVisibilityOff()
        actor = vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(0.92, 0.92, 0.95)
        actor.GetProperty().SetAmbient(0.35)
        renderer.AddActor(actor)

    b = image.GetBounds()
    c = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])]
    size = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5
    floor = vtkPlaneSource()
    floor.SetOrigin(c[0] - size, b[2], c[2] - size)
    floor.SetPoint1(c[0] + size, b[2], c[2] - size)
    floor.SetPoint2(c[0] - size, b[2], c[2] + size)
    floor_mapper = vtkPolyDataMapper()
    floor_mapper.SetInputConnection(floor.GetOutputPort())
    floor_actor = vtkActor()
    floor_actor.SetMapper(floor_mapper)
    floor_actor.GetProperty().SetColor(0.55, 0.52, 0.48)
    renderer.AddActor(floor_actor)

    renderer.AutomaticLightCreationOff()
    sun = vtkLight()
    sun.SetLightTypeToSceneLight()
    sun.PositionalOff()
    sun.SetPosition(0.25, 0.35, -0.9)  # from behind the data: shafts run towards the camera
    sun.SetFocalPoint(0, 0, 0)
    renderer.AddLight(sun)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(c[0] + 0.3 * size, c[1] + 0.08 * size, c[2] + 1.5 * size)
    camera.SetFocalPoint(c[0], c[1] - 0.02 * size, c[2])
    camera.SetViewAngle(40)
    renderer.ResetCameraClippingRange()

    scattering = vtkPrefilteredScatteringPass()  # the medium relative to the scene: any unit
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
    print("wrote %s (%s at iso %.4g%s)" % (args.output, os.path.basename(args.file), iso,
                                           ", volume" if args.volume else ""))


if __name__ == "__main__":
    main()
