"""A new user's pipeline in Render View (Light Scattering), every property at its default,
the orientation axes on as ParaView has them: Wavelet, Contour at 150, a Plane
behind it, ResetCamera; then the Wavelet with the Volume representation.

    TestPluginUserScene.py --plugin LightScattering.so --baseline-dir DIR --output-dir DIR

Checks, each against a measured failure before the fix:
- the lighting reads as ParaView's: in vacuum the view's contour keeps the plain Render View's
  contrast (the sun takes the light kit's key light's place), and a white plane facing the sun
  and the camera is not shaded past 1 (the sun added to the whole kit saturated it);
- the contour and the volume are drawn (ParaView's plain Render View as the comparison: the
  view with the medium keeps the geometry's structure, the old defaults made it one flat grey);
- a screenshot at 4x the view's size (rendered in tiles) equals the view's own image after
  downsampling (it showed dark diagonal bands: 22.5 levels);
- parallel projection keeps the medium (it rendered without scattering);
- both images match their baselines (mean absolute difference in 8-bit levels).
"""
import argparse
import os
import sys

from paraview.simple import *  # noqa: F401,F403

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pssBaseline import check_against_baseline, read_png as read  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("-B", "--baseline-dir", dest="baseline_dir", required=True)
parser.add_argument("-T", "--output-dir", dest="output_dir", required=True)
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
W, H = 320, 180




def shot(view, name, size=(W, H)):
    path = os.path.join(args.output_dir, "TestPluginUserScene-%s.png" % name)
    SaveScreenshot(path, view, ImageResolution=list(size))
    return path, read(path)


def against_baseline(path, image):
    check_against_baseline(path, os.path.join(args.baseline_dir, os.path.basename(path)), args.output_dir)


def contrast(image):
    return float(image[:, :, 0].std())


wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
plane = Plane(Origin=[-30, -30, -12], Point1=[30, -30, -12], Point2=[-30, 30, -12])

views = {}
for kind in ("RenderView", "LightScatteringRenderView"):
    view = CreateView(kind)
    view.ViewSize = [W, H]
    Show(contour, view)
    Show(plane, view)
    view.ResetCamera()
    Render(view)
    views[kind] = view

plain = shot(views["RenderView"], "plain-contour")[1]
path, image = shot(views["LightScatteringRenderView"], "contour")
view = views["LightScatteringRenderView"]
view.OpticalDepth = 0
Render(view)
vacuum = contrast(shot(view, "contour-vacuum")[1]) / contrast(plain)
view.OpticalDepth = 1
print("contour in vacuum: contrast against the plain Render View %.2f" % vacuum)
assert 0.9 < vacuum < 1.1, vacuum  # the sun added to the whole light kit: 1.45
# The medium at its default optical depth 1 dims the farthest surface to e^-1 and lifts the
# background with its haze; the old defaults (an extinction of 0.05 per unit) left one flat grey.
kept = contrast(image) / contrast(plain)
print("contour: contrast kept against the plain Render View %.2f" % kept)
view.ExtinctionMode, view.Extinction = 1, 0.05
Render(view)
fog = contrast(shot(view, "contour-fog")[1]) / contrast(plain)
view.ExtinctionMode, view.Extinction = 0, 0.05
print("contour at the old defaults: contrast kept %.2f" % fog)
assert kept > 0.25 > fog, (kept, fog)

# A screenshot larger than the view, rendered in 4 x 4 tiles, downsampled.
big = shot(views["LightScatteringRenderView"], "contour-4x", (4 * W, 4 * H))[1]
small = big.reshape(H, 4, W, 4, 3).mean(axis=(1, 3))
tiled = float(abs(small - image).mean())
print("4x tiled screenshot downsampled against the view: %.2f levels mean" % tiled)
assert tiled < 1.0, tiled
against_baseline(path, image)

# Parallel projection keeps the medium (it used to drop it: 0.0 levels from scattering off).
view = views["LightScatteringRenderView"]
view.CameraParallelProjection = 1
Render(view)
parallel = shot(view, "contour-parallel")[1]
view.ScatteringScale = 0
Render(view)
plain_parallel = shot(view, "contour-parallel-off")[1]
view.ScatteringScale = 2
view.CameraParallelProjection = 0
effect = float(abs(parallel - plain_parallel).mean())
print("parallel projection: the medium changes the image by %.1f levels mean" % effect)
assert effect > 5.0, effect

# A white plane facing the sun and the camera, in vacuum: its brightest pixel below 255.
Hide(contour, view)
view.OpticalDepth = 0
view.SunDirection = [0, 0, -1]
Render(view)
lit = shot(view, "plane-facing")[1]
brightest = float(lit.max())
print("white plane facing the sun and the camera: brightest %.0f levels" % brightest)
assert brightest < 250, brightest  # the sun added to the whole kit: 255 on the whole plane
view.OpticalDepth = 1
view.SunDirection = [-0.3, -0.85, -0.43]
Show(contour, view)
Render(view)

# The Volume representation (ParaView's GPU ray cast, inside the pass's framebuffer).
for kind, view in views.items():
    Hide(contour, view)
    Hide(plane, view)
    display = Show(wavelet, view)
    display.SetRepresentationType("Volume")
    ColorBy(display, ("POINTS", "RTData"))
    view.ResetCamera()
    Render(view)
plain = shot(views["RenderView"], "plain-volume")[1]
path, image = shot(views["LightScatteringRenderView"], "volume")
Hide(wavelet, views["LightScatteringRenderView"])
Render(views["LightScatteringRenderView"])
background = shot(views["LightScatteringRenderView"], "no-volume")[1]
changed = float((abs(image - background).max(axis=2) > 16).mean())
print("volume: %.1f%% of the pixels differ by more than 16 levels from the view without it" % (100 * changed))
assert changed > 0.1, changed  # the volume used to be missing: 0
against_baseline(path, image)
# What runs after a preset, read back through the information-only properties.
view = views["LightScatteringRenderView"]
for preset, m in ((0, 8), (2, 32), (1, 16)):
    view.Preset = preset
    Render(view)
    view.UpdatePropertyInformation()
    used = view.GetPropertyValue("CoefficientsInUse")
    size = list(view.GetPropertyValue("ShadowMapSizeInUse"))
    print("preset %d: M %d in use, rectified map %s" % (preset, used, size))
    assert used == m and len(size) == 2 and min(size) > 0, (preset, used, size)
print("TestPluginUserScene passed")
