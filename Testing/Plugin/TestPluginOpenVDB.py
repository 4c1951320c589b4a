"""The OpenVDB reader in ParaView: File > Open of a .vdb, Contour, Render View
(Light Scattering).

    TestPluginOpenVDB.py --plugin LightScattering.so --data-dir DIR --output-dir DIR

Checks:
- OpenDataFile picks the plugin's reader for .vdb (ReaderFactory), and its Grids property lists
  the file's grid (Data/plume.vdb: density) for selection;
- the output is the grid's image: the active voxels' box (67 x 125 x 64 points at 0.02);
- the plume's isosurface (Contour at a quarter of the densest voxel) casts a shadow shaft into
  the medium: outside the contour's own pixels (where it and the view without it differ in
  vacuum), the view with the contour is darker than without it over many pixels;
- the plume as a volume (Volume representation) casts that shadow too (VolumeShadowThreshold),
  and with VolumeShadowMode Off it does not;
- with VolumeShadowMode Graded (the default), ray-marched and prefiltered, the volume's own
  transmittance shadows the medium: a thin plume (peak opacity 0.05) darkens it, much less than the
  threshold's binary shadow does;
- a truncated file gives an error and an empty output, and the session goes on.
"""
import argparse
import os
import shutil

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data-dir", required=True)
parser.add_argument("--output-dir", required=True)
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
W, H = 320, 180
failures = []


def check(ok, what):
    print(("ok: " if ok else "FAILED: ") + what)
    if not ok:
        failures.append(what)


def shot(name):
    path = os.path.join(args.output_dir, "TestPluginOpenVDB-%s.png" % name)
    SaveScreenshot(path, view, ImageResolution=[W, H])
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    d = r.GetOutput().GetDimensions()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(d[1], d[0], -1)[:, :, :3].astype(float)


plume_file = os.path.join(args.data_dir, "plume.vdb")
reader = OpenDataFile(plume_file)
check(reader is not None and reader.GetXMLName() == "OpenVDBReader",
      "OpenDataFile picks the OpenVDB reader (%s)" % (reader.GetXMLName() if reader else None))
grids = reader.GetProperty("GridInfo")[::2] if reader else []
check(list(grids) == ["density"], "the grid list: %s" % list(grids))
check(list(reader.Grids) == ["density"], "every grid selected by default: %s" % list(reader.Grids))
reader.UpdatePipeline()
info = reader.GetDataInformation()
extent = info.GetExtent()
dims = [extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1]
check(dims == [67, 125, 64], "the active voxels' box: %s points" % dims)
rng = reader.PointData["density"].GetRange()
check(rng[0] == 0.0 and 0.9 < rng[1] <= 1.0, "density's range %s" % (rng,))

iso = 0.25 * rng[1]
contour = Contour(Input=reader, ContourBy=["POINTS", "density"], Isosurfaces=[iso])
b = info.GetBounds()
size = ((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) ** 0.5
cx, cy, cz = 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5])
floor = Plane(Origin=[cx - size, b[2], cz - size], Point1=[cx + size, b[2], cz - size],
              Point2=[cx - size, b[2], cz + size])
view = CreateView("LightScatteringRenderView")
view.ViewSize = [W, H]
view.OrientationAxesVisibility = 0
# The Sun from behind the plume, a little across: its shadow shaft runs towards the camera.
view.SunDirection = [-0.25, -0.35, 0.9]
contour_display = Show(contour, view)
ColorBy(contour_display, None)  # solid: the volume's colour map below must not recolour it
Show(floor, view)
# The view of pss-render --scene plume.
view.CameraPosition = [cx + 0.3 * size, cy + 0.08 * size, cz + 1.5 * size]
view.CameraFocalPoint = [cx, cy - 0.02 * size, cz]
view.CameraViewUp = [0, 1, 0]
view.CameraViewAngle = 40

shaded = shot("contour")
Hide(contour, view)
without = shot("no-contour")
view.OpticalDepth = 0.0
vacuum_without = shot("vacuum-no-contour")
Show(contour, view)
vacuum = shot("vacuum-contour")
view.OpticalDepth = 1.0
footprint = abs(vacuum - vacuum_without).max(axis=2) > 0
outside = ~footprint
darker = (without - shaded).mean(axis=2)[outside]
shaft = (darker > 2).sum()
print("contour: %d pixels its own, %d outside it darker by more than 2 levels (mean %.2f there)"
      % (footprint.sum(), shaft, darker[darker > 2].mean() if shaft else 0))
check(footprint.sum() > 500, "the contour is in view")
check(shaft > 1000, "the plume's isosurface casts a shadow shaft into the medium")

# The plume as a volume: it casts the shadow through its opacity-thresholded caster (the
# threshold mode; graded, the default, is measured below).
Hide(contour, view)
view.VolumeShadowMode = 0
volume = Show(reader, view)
volume.SetRepresentationType("Volume")
ColorBy(volume, ("POINTS", "density"))
opacity = GetOpacityTransferFunction("density")
opacity.Points = [0.0, 0.0, 0.5, 0.0, iso - 0.05, 0.0, 0.5, 0.0, iso + 0.05, 1.0, 0.5, 0.0, rng[1], 1.0, 0.5, 0.0]
volume_shadowed = shot("volume")
view.VolumeShadowMode = 2
volume_unshadowed = shot("volume-no-shadow")
view.VolumeShadowMode = 0
volume_darker = (volume_unshadowed - volume_shadowed).mean(axis=2)[outside]
volume_shaft = (volume_darker > 2).sum()
print("volume: %d pixels outside the contour's darker by more than 2 levels with volume shadows"
      % volume_shaft)
check(volume_shaft > 0.5 * shaft, "the volume casts the shadow too (%d of the contour's %d pixels)"
      % (volume_shaft, shaft))

# Graded volume shadows: the ray-marched method attenuates the light by the volume's
# transmittance instead of the threshold's binary shadow. A thin plume (its opacity at most
# 0.05) holds back little light; the threshold, relative to its largest opacity, casts the
# same hard shaft as for the dense one.
opacity.Points = [0.0, 0.0, 0.5, 0.0, rng[1], 0.05, 0.5, 0.0]


def darkening(method, name):
    """The thin plume's mean darkening outside the contour's pixels, (threshold, graded)."""
    view.ScatteringMethod = method
    view.VolumeShadowMode = 2
    unshadowed = shot("volume-%s-no-shadow" % name)
    view.VolumeShadowMode = 0
    threshold = shot("volume-%s" % name)
    view.VolumeShadowMode = 1
    graded = shot("volume-%s-graded" % name)
    return tuple((unshadowed - image).mean(axis=2)[outside].mean() for image in (threshold, graded))


# Both methods that grade: the ray march, and the prefiltered method (the view's default),
# whose texels carry their visibility through the volume in the filtered basis.
for method, name in ((1, "marched"), (0, "prefiltered")):
    threshold_darker, graded_darker = darkening(method, name)
    print("thin plume, %s, mean darkening outside the contour's pixels: threshold %.3f, graded "
          "%.3f levels" % (name, threshold_darker, graded_darker))
    check(graded_darker > 0.01, "graded volume shadows darken the medium (%s)" % name)
    check(graded_darker < 0.5 * threshold_darker,
          "a thin volume's graded shadow is fainter than the threshold's (%s)" % name)
Hide(reader, view)

# A truncated file: an error, an empty output, and the session goes on.
broken = os.path.join(args.output_dir, "TestPluginOpenVDB-truncated.vdb")
with open(plume_file, "rb") as f:
    data = f.read()
with open(broken, "wb") as f:
    f.write(data[: len(data) // 3])
bad = OpenVDBReader(FileName=broken)
bad.UpdatePipeline()
check(bad.GetDataInformation().GetNumberOfPoints() == 0, "a truncated file: an empty output")
Show(contour, view)
again = shot("after-error")
check(abs(again - shaded).mean() < 0.5, "the view renders as before after the error")

print("TestPluginOpenVDB %s" % ("passed" if not failures else "failed: " + "; ".join(failures)))
