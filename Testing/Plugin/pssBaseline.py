"""The plugin tests' verdict on an image against its baseline: VTK's own first
(vtkTesting::RegressionTest, given the baseline as -V and the output directory as -T, as
vtk_add_test passes them), then the stricter mean difference per pixel of
Testing/VTK/pssTestBaseline.h on top (VTK's thresholded error alone passed very different
images)."""
import os

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

VTK_THRESHOLD = 10.0  # vtkRegressionTestImage's


def read_png(path):
    """The image's RGB as a float array of shape (height, width, 3), in 8-bit levels."""
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    d = r.GetOutput().GetDimensions()
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(d[1], d[0], -1)[:, :, :3].astype(float)


def check_against_baseline(path, baseline, temp_dir, mean_threshold=0.5):
    """Raises unless the PNG at @p path passes VTK's regression test and differs from
    @p baseline by at most @p mean_threshold levels on average; returns that mean."""
    if not os.path.exists(baseline):
        raise RuntimeError("baseline %s is missing; the image is %s" % (baseline, path))
    testing = vtkTesting()
    for argument in ("-V", baseline, "-T", temp_dir):
        testing.AddArgument(argument)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    if testing.RegressionTest(reader, VTK_THRESHOLD) != vtkTesting.PASSED:
        raise RuntimeError("%s fails VTK's regression test against %s" % (path, baseline))
    a, b = read_png(path), read_png(baseline)
    mean = float(abs(a - b).mean()) if a.shape == b.shape else float("inf")
    print("%s against its baseline: VTK's test passed, %.3f levels mean" % (os.path.basename(path), mean))
    if not mean <= mean_threshold:
        raise RuntimeError("%s differs from its baseline: %.3f > %.3f levels mean" % (path, mean, mean_threshold))
    return mean
