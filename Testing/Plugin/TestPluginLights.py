"""A spotlight from ParaView's Light Inspector scatters in Render View (Light Scattering):
Wavelet, Contour at 150 over a Plane, the view's Sun switched off, a light added
with AddLight (what the Light Inspector's "Add Light" does) made a positional scene light with
a 25-degree cone, shining across the view.

    TestPluginLights.py --plugin LightScattering.so --baseline-dir DIR --output-dir DIR

Checks:
- the medium lights the spot's cone: against the same view in vacuum (OpticalDepth 0), the
  background inside the shaft keeps more light than the background outside the cone (the
  medium dims ParaView's background everywhere and adds the spot's light in its cone only);
- with the Sun on as well, both scatter: the spot adds its shaft to the Sun's image, and
  nothing outside its cone;
- a light texture (LightTextureFileName, Testing/Data/gobo-window.png) colours the spot's
  shaft and leaves the rest of the image alone; an unreadable file is refused and the view
  renders without one;
- the shaft and the contour's shadow match the baseline (mean absolute difference in 8-bit
  levels, as the other plugin tests).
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
parser.add_argument("--data-dir", required=True)
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
W, H = 320, 180




def shot(name):
    path = os.path.join(args.output_dir, "TestPluginLights-%s.png" % name)
    SaveScreenshot(path, view, ImageResolution=[W, H])
    return path, read(path)


wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
plane = Plane(Origin=[-30, -30, -12], Point1=[30, -30, -12], Point2=[-30, 30, -12])
view = CreateView("LightScatteringRenderView")
view.ViewSize = [W, H]
view.OrientationAxesVisibility = 0
Show(contour, view)
Show(plane, view)
view.ResetCamera()
view.SunEnabled = 0
# The baseline is the prefiltered method's: the Adaptive preset's timed choice of the ray march
# for a spot depends on the renderer.
view.TimedMethodChoice = 0
spot = AddLight(view=view)
spot.Coords = "Scene"
spot.Type = "Positional"
spot.Position = [40, 30, 10]
spot.FocalPoint = [0, 0, 0]
spot.ConeAngle = 25
spot.Intensity = 2
Render(view)
path, lit = shot("spot")
view.OpticalDepth = 0
Render(view)
_, vacuum = shot("spot-vacuum")

# The shaft crosses the upper left of the view, beside the plane, over ParaView's background;
# the lower left lies outside the cone. Rows and columns from the image, top row first.
shaft = (lit[20:70, 0:90] - vacuum[20:70, 0:90]).mean()
elsewhere = (lit[140:180, 0:60] - vacuum[140:180, 0:60]).mean()
print("the medium changes the background by %.1f levels in the shaft, %.1f outside the cone" % (shaft, elsewhere))
assert shaft > elsewhere + 10.0, (shaft, elsewhere)

# With the Sun on as well, both lights scatter (every scene light that is on, up to 4): the
# spot adds its shaft, and nothing outside its cone (measured 16.0 and 0.0 levels).
view.OpticalDepth = 1
view.SunEnabled = 1
Render(view)
_, withSun = shot("spot-and-sun")
spot.Enable = 0
Render(view)
_, sunAlone = shot("sun")
added = (withSun[20:70, 0:90] - sunAlone[20:70, 0:90]).mean()
outside = abs(withSun[140:180, 0:60] - sunAlone[140:180, 0:60]).mean()
print("with the Sun on, the spot adds %.1f levels in its shaft and %.1f outside its cone" % (added, outside))
assert added > 10.0 and outside < 2.0, (added, outside)

# The light texture: the window's warm and cool panes and dark bars in the spot's shaft (the
# Sun off, so that the spot is the first scattering light).
view.SunEnabled = 0
spot.Enable = 1
Render(view)
_, plain = shot("spot-again")
view.LightTextureFileName = os.path.join(args.data_dir, "gobo-window.png")
Render(view)
_, patterned = shot("spot-gobo")
inShaft = abs(patterned[20:70, 0:90] - plain[20:70, 0:90]).mean()
outside = abs(patterned[140:180, 0:60] - plain[140:180, 0:60]).mean()
# The panes' colours: the shaft's light is no longer the spot's white.
light = (patterned[20:70, 0:90] - vacuum[20:70, 0:90]).reshape(-1, 3).mean(axis=0)
white = (plain[20:70, 0:90] - vacuum[20:70, 0:90]).reshape(-1, 3).mean(axis=0)
print("the light texture changes the shaft by %.1f levels, outside the cone by %.2f; the shaft's "
      "light RGB %s, without it %s" % (inShaft, outside, light.round(1), white.round(1)))
assert inShaft > 2.0 and outside < 0.5, (inShaft, outside)
assert abs((light[2] - light[0]) - (white[2] - white[0])) > 1.0, (light, white)
view.LightTextureFileName = os.path.join(args.output_dir, "no-such-image.png")
Render(view)
_, refused = shot("spot-refused")
assert abs(refused - plain).mean() < 0.05, "an unreadable texture: the view renders without one"
view.LightTextureFileName = ""

check_against_baseline(path, os.path.join(args.baseline_dir, os.path.basename(path)), args.output_dir)
print("TestPluginLights passed")
