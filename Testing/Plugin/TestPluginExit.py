"""Every pvbatch and pvpython script exits 0: the view's graphics resources are released while
its window lives, whatever the script did before it ended.

    TestPluginExit.py --plugin LightScattering.so --output-dir DIR [--delete]

The sequence that crashed on exit (SIGSEGV in the view's destructor, a texture freed against
a window already gone): a screenshot 4 times the view's size (tiles), parallel projection, a
render, ScatteringScale 0, a render, screenshots; then every method, a preset, a resize and a
transparent screenshot. With --delete the view is deleted by Delete(view); without, by the end
of the script. With --short, a user's script that ended in the crash too: a contour over a
plane, screenshots at the view's size and at 4x, parallel projection and one, ScatteringScale 0
and one, the end. With --sys-exit the script ends in sys.exit(0) after deleting its views, the
way ParaView 5.11 needs for any view: without the Delete, pvbatch exits 1 after sys.exit for
its own Render View too (an X error, GLXBadContext, from a view deleted after exit() has begun).
ctest runs it through RunChecked.sh, which fails on a non-zero exit code.
"""
import argparse
import os
import sys

from paraview.simple import *  # noqa: F401,F403

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--output-dir", required=True)
parser.add_argument("--delete", action="store_true")
parser.add_argument("--short", action="store_true",
                    help="the user's script: screenshots at the view's size and at 4x, a parallel "
                    "projection and one, the scattering off and one, then the end")
parser.add_argument("--sys-exit", action="store_true",
                    help="end in sys.exit(0) after Delete of every view")
args = parser.parse_args()
LoadPlugin(args.plugin, remote=False, ns=globals())
os.makedirs(args.output_dir, exist_ok=True)
out = os.path.join(args.output_dir, "exit")

wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
view = CreateView("LightScatteringRenderView")
if args.short:
    plane = Plane(Origin=[-12, -12, -12], Point1=[12, -12, -12], Point2=[-12, 12, -12])
    Show(contour, view)
    Show(plane, view)
    view.ResetCamera()
    size = list(view.ViewSize)
    SaveScreenshot(out + "-short-1x.png", view, ImageResolution=size)
    SaveScreenshot(out + "-short-4x.png", view, ImageResolution=[4 * size[0], 4 * size[1]])
    view.CameraParallelProjection = 1
    SaveScreenshot(out + "-short-parallel.png", view, ImageResolution=size)
    view.ScatteringScale = 0
    SaveScreenshot(out + "-short-off.png", view, ImageResolution=size)
else:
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
if args.sys_exit:
    for v in GetViews():
        Delete(v)
    sys.exit(0)
