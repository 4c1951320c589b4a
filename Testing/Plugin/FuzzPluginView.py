"""Every property tried: the Light Scattering view's properties set to random values within and
past their XML domains, in random order, with a frame rendered between changes.

The properties and their domains are read from the plugin's own XML (so a new property is
fuzzed without touching this file): enumerations get their entries and values beside them,
ranges values inside, at the ends and past them, booleans 0, 1 and others, doubles also NaN,
infinities and huge values. Every few changes a screenshot is saved and read back: it must
have the view's size and not be black. The process must not crash or hang (ctest runs it
through RunChecked.sh, which fails on a non-zero exit code). The counts are printed.

    FuzzPluginView.py --plugin LightScattering.so --xml LightScatteringView.xml --output-dir DIR
        [--changes N] [--seed S]
"""
import argparse
import math
import os
import random
import xml.etree.ElementTree as ET

from paraview.simple import *  # noqa: F401,F403
from vtkmodules.vtkIOImage import vtkPNGReader

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--xml", required=True)
parser.add_argument("--output-dir", required=True)
parser.add_argument("--changes", type=int, default=int(os.environ.get("PSS_FUZZ_CASES", "150")))
parser.add_argument("--seed", type=int, default=int(os.environ.get("PSS_FUZZ_SEED", "43")))
args = parser.parse_args()
random.seed(args.seed)
os.makedirs(args.output_dir, exist_ok=True)


def view_properties(path):
    """(name, kind, elements, domain) of the view's settable properties."""
    root = ET.parse(path).getroot()
    view = root.find(".//RenderViewProxy[@name='LightScatteringRenderView']")
    out = []
    for prop in view:
        kind = {"IntVectorProperty": "int", "DoubleVectorProperty": "double"}.get(prop.tag)
        if not kind or prop.get("information_only") == "1":
            continue
        domain = None
        enum = prop.find("EnumerationDomain")
        rng = prop.find("IntRangeDomain") if kind == "int" else prop.find("DoubleRangeDomain")
        if enum is not None:
            domain = ("enum", [int(e.get("value")) for e in enum.findall("Entry")])
        elif prop.find("BooleanDomain") is not None:
            domain = ("bool", [0, 1])
        elif rng is not None:
            lo = [float(v) for v in rng.get("min", "0").split()]
            hi = [float(v) for v in rng.get("max", "").split()] if rng.get("max") else None
            domain = ("range", (lo, hi))
        out.append((prop.get("name"), kind, int(prop.get("number_of_elements", "1")), domain))
    return out


def value(kind, domain, i):
    """One element's value: inside the domain most of the time, else at or past its edges."""
    r = random.random()
    if domain and domain[0] in ("enum", "bool"):
        entries = domain[1]
        if r < 0.7:
            return random.choice(entries)
        return random.choice((min(entries) - 1, max(entries) + 1, -7, 1 << 20))
    lo, hi = (domain[1] if domain else ([0.0], None))
    lo = lo[min(i, len(lo) - 1)]
    hi = hi[min(i, len(hi) - 1)] if hi else lo + 10.0
    if r < 0.55:
        v = random.uniform(lo, hi)
    elif r < 0.7:
        v = random.choice((lo, hi))
    elif r < 0.85:
        v = random.choice((lo - 1e-3 * (hi - lo + 1), hi + 1e-3 * (hi - lo + 1), -hi, 100 * hi))
    else:
        v = random.choice((1e30, -1e30, float("nan"), float("inf"), -float("inf"))) if kind == "double" \
            else random.choice((-(1 << 30), 1 << 30))
    return int(round(v)) if kind == "int" and math.isfinite(v) else v


LoadPlugin(args.plugin, remote=False, ns=globals())
wavelet = Wavelet()
contour = Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[150.0])
plane = Plane(Origin=[-12, -12, -12], Point1=[12, -12, -12], Point2=[-12, 12, -12])
view = CreateView("LightScatteringRenderView")
view.ViewSize = [160, 90]
Show(contour, view)
Show(plane, view)
view.ResetCamera()
Render(view)

props = view_properties(args.xml)
reader = vtkPNGReader()
counts = {"changes": 0, "past the domain": 0, "screenshots": 0}
failures = []
for change in range(args.changes):
    name, kind, elements, domain = random.choice(props)
    if name in ("LightTextureFileName",):
        continue
    values = [value(kind, domain, i) for i in range(elements)]
    inside = True
    if domain and domain[0] in ("enum", "bool"):
        inside = all(v in domain[1] for v in values)
    elif domain:
        lo, hi = domain[1]
        inside = all(isinstance(v, (int, float)) and math.isfinite(v) and v >= lo[min(i, len(lo) - 1)] and
                     (not hi or v <= hi[min(i, len(hi) - 1)]) for i, v in enumerate(values))
    counts["past the domain"] += 0 if inside else 1
    try:
        view.GetProperty(name).SetData(values if elements > 1 else values[0])
    except Exception as e:  # a value the proxy itself refuses (e.g. an int property given NaN)
        print("change %d: %s = %s refused by the proxy: %s" % (change, name, values, e))
        continue
    counts["changes"] += 1
    if change % 10 == 9:
        out = os.path.join(args.output_dir, "fuzz-view.png")
        SaveScreenshot(out, view, ImageResolution=[160, 90])
        reader.SetFileName(out)
        reader.Modified()
        reader.Update()
        image = reader.GetOutput()
        dims = image.GetDimensions()
        largest = image.GetPointData().GetScalars().GetRange(0)[1] if image.GetPointData().GetScalars() else 0
        counts["screenshots"] += 1
        if dims[0] != 160 or dims[1] != 90 or largest <= 0:
            failures.append("change %d (%s = %s): screenshot %s, largest red %g" % (change, name, values, dims, largest))
    else:
        Render(view)

print("view fuzz (seed %d): %d changes (%d past their domain), %d screenshots, %d failed"
      % (args.seed, counts["changes"], counts["past the domain"], counts["screenshots"], len(failures)))
for f in failures:
    print(f)
if not failures:
    print("FuzzPluginView passed", flush=True)
