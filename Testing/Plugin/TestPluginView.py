"""The ParaView plugin end to end, run by pvpython or pvbatch:

    TestPluginView.py --plugin LightScattering.so -V B.png -T TEMP --output OUT.png
        [--url cs://localhost:PORT]        client-server: the plugin on both sides
        [--state STATE.pvsm]               save non-default properties, reset, load, compare

It loads the plugin, creates "Render View (Light Scattering)", sets properties, renders the
spheres scene, and compares the screenshot with the baseline: ParaView's regression test
(smtesting, VTK's -V and -T) and the mean absolute difference in 8-bit levels on top."""
import argparse
import os

import paraview.simple
from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkIOImage import vtkPNGReader

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("-V", "--baseline", dest="baseline", required=True)
parser.add_argument("-T", dest="temp", required=True)
parser.add_argument("--output", required=True)
parser.add_argument("--url")
parser.add_argument("--state")
parser.add_argument("--mean-threshold", dest="threshold", type=float, default=0.5)  # levels
args = parser.parse_args()

if args.url:
    Connect(args.url.split("://")[1].split(":")[0], int(args.url.rsplit(":", 1)[1]))
    LoadPlugin(args.plugin, remote=True, ns=globals())
LoadPlugin(args.plugin, remote=False, ns=globals())

NON_DEFAULT = {"OpticalDepth": 0.6, "ScatteringScale": 1.5, "Anisotropy": 0.3,
               "NumberOfCoefficients": 32, "StoragePrecision": 32, "SunIntensity": 1.2}


def make_scene():
    view = CreateView("LightScatteringRenderView")
    view.ViewSize = [400, 225]
    view.OrientationAxesVisibility = 0
    view.Background = [0.02, 0.02, 0.03]
    for name, value in NON_DEFAULT.items():
        setattr(view, name, value)
    view.SunDirection = [-0.5, -0.6, 0.62]
    for center, radius in (([0, 1, 0], 1.0), ([-2.6, 0.7, 1.2], 0.7), ([2.4, 0.8, -1.0], 0.8)):
        display = Show(Sphere(Center=center, Radius=radius, ThetaResolution=48, PhiResolution=24), view)
        display.DiffuseColor = [0.8, 0.3, 0.25]
    Show(Plane(Origin=[-15, 0, -15], Point1=[15, 0, -15], Point2=[-15, 0, 15]), view)
    # After the first Show, which resets the camera.
    view.CameraPosition = [0, 4, 11]
    view.CameraFocalPoint = [0, 1, 0]
    view.CameraViewUp = [0, 1, 0]
    view.CameraViewAngle = 40
    view.CameraParallelProjection = 0
    return view


def screenshot(view, path):
    Render(view)
    SaveScreenshot(path, view, ImageResolution=[400, 225])


def difference(a, b):
    """Mean absolute difference in 8-bit levels (the verdict of Testing/VTK/pssTestBaseline.h:
    VTK's thresholded image error let very different images pass)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    images = []
    for path in (a, b):
        r = vtkPNGReader()
        r.SetFileName(path)
        r.Update()
        images.append(vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].astype(float))
    if images[0].shape != images[1].shape:
        return float("inf")
    return float(abs(images[0] - images[1]).mean())


# The scene sets its own camera: no reset on the first render (as ParaView's own tests).
paraview.simple._DisableFirstRenderCameraReset()
view = make_scene()
# The properties are the view's: a default left alone is the pass's default.
assert view.GetProperty("NumberOfRegions").GetData() == 1
assert view.Rectification == "Auto", view.Rectification
screenshot(view, args.output)

if args.state:
    SaveState(args.state)
    ResetSession()
    LoadPlugin(args.plugin, remote=False, ns=globals())
    LoadState(args.state)
    view = GetActiveView()
    assert view.GetXMLName() == "LightScatteringRenderView", view.GetXMLName()
    for name, value in NON_DEFAULT.items():
        got = view.SMProxy.GetProperty(name).GetElement(0)
        assert abs(float(got) - value) < 1e-12, (name, got, value)
    reloaded = args.output.replace(".png", "-reloaded.png")
    screenshot(view, reloaded)
    error = difference(reloaded, args.output)
    print("state file: properties restored; image difference after reload %g" % error)
    assert error <= args.threshold, error

# ImageSampleDistance reaches the pass: one ray per 2 x 2 pixels changes the shafts'
# edges a little and nothing else.
view.ImageSampleDistance = 2
sampled = args.output.replace(".png", "-isd2.png")
screenshot(view, sampled)
view.ImageSampleDistance = 1
error = difference(sampled, args.output)
print("ImageSampleDistance 2: image difference %g" % error)
assert 0.0 < error <= 0.5, error

# Failures raise: pvpython exits non-zero on them. (No sys.exit: ParaView 5.11's pvpython
# crashes in its teardown after sys.exit, even with only its own render view.)
if not os.path.exists(args.baseline):
    raise RuntimeError("baseline %s is missing; the image is %s" % (args.baseline, args.output))
# ParaView's own harness on the view (vtkSMTesting, reading -V and -T from the command line).
from paraview import smtesting  # noqa: E402
if not smtesting.DoRegressionTesting(view.SMProxy):
    raise RuntimeError("the view fails ParaView's regression test against %s" % args.baseline)
error = difference(args.output, args.baseline)
print("image difference against %s: %g (threshold %g)" % (args.baseline, error, args.threshold))
if error > args.threshold:
    raise RuntimeError("the image differs from its baseline: %g > %g" % (error, args.threshold))
