"""Parallel ParaView renders the serial image: the cases of ParallelScene.py from
serial pvbatch, from `mpiexec -np N pvbatch --mpi` and from a pvpython client of an
`mpiexec -np 2 pvserver`, compared image by image.

    TestPluginParallel.py --reference PREFIX --candidate PREFIX [--bound LEVELS]

For each case, the mean absolute difference in 8-bit levels over the image and over its
brightest tenth (the lit surfaces and the shafts), each within the case's bound. IceT's own
differences (silhouettes) measured 0.23 levels mean with the medium off; with it, the pass
attenuates IceT's composited 8-bit colour where serial ParaView gives it a float one, which
moves about half the pixels by one level (0.43 to 0.51 mean, 0.84 to 1.19 over the brightest
tenth): bound 1.0 and 2.0. The in-scattered light alone does not go through IceT's colour:
bound 0.1 on the mean and 2 levels on any pixel (measured 0 and 0; with the light maps not
reduced over the ranks 0.23 and 13, the shadows of the other ranks' pieces missing). Without the global light map, bounds and composited alpha the floor went dark and
the haze brightened (93 levels mean, the issue's measurement).
"""
import argparse

import numpy

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

parser = argparse.ArgumentParser()
parser.add_argument("--reference", required=True)
parser.add_argument("--candidate", required=True)
args = parser.parse_args()
# case: bounds on the mean, over the brightest tenth, at the 99th percentile and on any pixel,
# in 8-bit levels. The bright cases: 1.5 mean and 8 at the 99th percentile (measured without
# the colour range pass: 3.9 mean, 34 at the 99th percentile on light-coloured).
BRIGHT = (1.5, 3.0, 8, 255)
CASES = {"wavelet": (1.0, 2.0, 255, 255), "wavelet-raymarch": (1.0, 2.0, 255, 255),
         "wavelet-minmax": (1.0, 2.0, 255, 255),
         "wavelet-absolute": (1.0, 2.0, 255, 255), "wavelet-scattering-only": (0.1, 0.1, 2, 2),
         "wavelet-height-fog": (1.0, 2.0, 255, 255),
         "reader": (1.0, 2.0, 255, 255), "reader-vacuum": (1.0, 2.0, 255, 255),
         "white": BRIGHT, "light-coloured": BRIGHT, "hdr": BRIGHT, "floor": BRIGHT,
         # IceT's ordered compositing carries no depth: the colour range pass reduces it
         # (without: 3.65 mean, 23 at the 99th percentile; docs/parallel.md).
         "volume": BRIGHT}


def read(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    d = r.GetOutput().GetDimensions()
    if d[0] <= 0:
        raise RuntimeError("cannot read %s" % path)
    return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).reshape(d[1], d[0], -1)[:, :, :3].astype(float)


failed = []
for case, (bound, brightBound, p99Bound, maxBound) in CASES.items():
    a = read("%s-%s.png" % (args.reference, case))
    b = read("%s-%s.png" % (args.candidate, case))
    diff = abs(a - b)
    brightness = a.sum(axis=2)
    bright = brightness >= sorted(brightness.ravel())[int(0.9 * brightness.size)]
    mean, brightMean, p99 = diff.mean(), diff[bright].mean(), numpy.percentile(diff, 99)
    print("%s: %.3f levels mean, %.3f over the brightest tenth, %.0f at the 99th percentile, %.0f at most"
          % (case, mean, brightMean, p99, diff.max()))
    if not (mean <= bound and brightMean <= brightBound and p99 <= p99Bound and diff.max() <= maxBound):
        failed.append(case)
if failed:
    raise SystemExit("FAILED: %s differ from the serial image" % ", ".join(failed))
print("TestPluginParallel passed")
