"""A dataset shown as Volume is the medium (DensityMode "Density volume") in Render View (Light
Scattering), under pvbatch or pvpython: the Wavelet as a Volume of opacity 0 (nothing of its
own shows or shadows), a Contour of it at 150 over a Plane casting shafts into it.

    TestPluginDensity.py --plugin LightScattering.so --output-dir DIR

Checks:
- the density volume's image differs from the homogeneous medium's (the medium follows RTData,
  dense where it is large, vacuum outside the Wavelet's box);
- Density Scale 0 with Outside Density 0 is vacuum: the image equals the view at Optical
  Depth 0 (within 0.5 levels, mean absolute difference in 8-bit levels), and the density
  volume's is not (the Wavelet's box of medium scatters).
"""
import argparse
import os
import sys

from paraview.simple import *  # noqa: F401,F403

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pssBaseline import read_png as read  # noqa: E402

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--output-dir", required=True)
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
W, H = 320, 180


def shot(name):
    path = os.path.join(args.output_dir, "TestPluginDensity-%s.png" % name)
    SaveScreenshot(path, view, ImageResolution=[W, H])
    return read(path)


def levels(a, b):
    return float(abs(a.astype(float) - b.astype(float)).mean())


wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
plane = Plane(Origin=[-30, -30, -12], Point1=[30, -30, -12], Point2=[-30, 30, -12])
view = CreateView("LightScatteringRenderView")
view.ViewSize = [W, H]
view.OrientationAxesVisibility = 0
Show(contour, view)
Show(plane, view)
volume = Show(wavelet, view)
volume.SetRepresentationType("Volume")
ColorBy(volume, ("POINTS", "RTData"))
opacity = GetOpacityTransferFunction("RTData")
opacity.Points = [37.0, 0.0, 0.5, 0.0, 277.0, 0.0, 0.5, 0.0]  # the Wavelet's range, all clear
view.ResetCamera()
view.TimedMethodChoice = 0

homogeneous = shot("homogeneous")
view.DensityMode = 2
view.DensityScale = 1.0 / 15.0  # RTData 15 is the medium's extinction: a dense box
dense = shot("density")
changed = levels(dense, homogeneous)
print("density volume against homogeneous: %.2f levels" % changed)
assert changed > 1.0, changed

view.DensityScale = 0.0
view.OutsideDensity = 0.0
empty = shot("empty")
view.DensityMode = 0
view.OpticalDepth = 0.0
vacuum = shot("vacuum")
off = levels(empty, vacuum)
print("density 0 against optical depth 0: %.3f levels" % off)
assert off <= 0.5, off
# The Wavelet's box of medium scatters: the density image is not vacuum's.
scattered = levels(dense, vacuum)
print("density volume against vacuum: %.2f levels" % scattered)
assert scattered > 0.3, scattered

print("TestPluginDensity passed")
