"""Every pvbatch and pvpython script exits 0: the view's graphics resources are released while
its window lives, whatever the script did before it ended.

    TestPluginExit.py --plugin LightScattering.so --output-dir DIR [--delete]

The sequence that crashed on exit (SIGSEGV in the view's destructor, a texture freed against
a window already gone): a screenshot 4 times the view's size (tiles), parallel projection, a
render, ScatteringScale 0, a render, screenshots; then every method, a preset, a resize and a
transparent screenshot. With --delete the view is deleted by Delete(view); without, by the end
of the script. ctest runs it through RunChecked.sh, which fails on a non-zero exit code.
"""
import argparse
import os

from paraview.simple import *  # noqa: F401,F403

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--output-dir", required=True)
parser.add_argument("--delete", action="store_true")
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
os.makedirs(args.output_dir, exist_ok=True)
out = os.path.join(args.output_dir, "exit")

wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
view = CreateView("LightScatteringRenderView")
view.ViewSize = [240, 135]
Show(contour, view)
view.ResetCamera()
Render(view)
SaveScreenshot(out + "-4x.png", view, ImageResolution=[960, 540])
view.CameraParallelProjection = 1
Render(view)
view.ScatteringScale = 0
Render(view)
SaveScreenshot(out + "-a.png", view, ImageResolution=[240, 135])
SaveScreenshot(out + "-b.png", view, ImageResolution=[480, 270])
view.ScatteringScale = 1
for method in (1, 2, 0):
    view.ScatteringMethod = method
    Render(view)
view.Preset = 0
view.ViewSize = [200, 120]
Render(view)
SaveScreenshot(out + "-c.png", view, ImageResolution=[400, 240], TransparentBackground=1)
if args.delete:
    Delete(view)
    del view
print("TestPluginExit passed", flush=True)
