"""The ParaView view's XML against the passes it forwards to: every default equal to the pass's
own, and every range inside the pass's (the slider's span may be the useful part of it, never
more). The passes' ranges are read by setting a value far outside and reading back the clamp.

    TestViewProperties.py LightScatteringView.xml
"""
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkObject
from prefilteredscattering import (vtkMinMaxScatteringPass, vtkPrefilteredScatteringPass,
                                   vtkRayMarchedScatteringPass)

# The view's own properties (its sun, method, preset, light file) have no pass counterpart.
VIEW_ONLY = {"ScatteringMethod", "Preset", "SunEnabled", "SunDirection", "SunIntensity",
             "SunColor", "LightTextureFileName"}
# Set as a list of values, one per component: only ones that take several.
PASSES = [vtkPrefilteredScatteringPass, vtkRayMarchedScatteringPass, vtkMinMaxScatteringPass]


def owner(name):
    for kind in PASSES:
        if hasattr(kind, "Get" + name):
            return kind
    return None


def values(text, kind):
    return [kind(v) for v in text.split()] if text else []


def read(p, name):
    v = getattr(p, "Get" + name)()
    return [float(x) for x in v] if isinstance(v, (tuple, list)) else [float(v)]


def clamp_of(kind, name, value, n):
    """What the pass keeps when asked for @p value (every component)."""
    p = kind()
    setter = getattr(p, "Set" + name)
    setter(*([value] * n))
    return read(p, name)


vtkObject.GlobalWarningDisplayOff()  # the clamps below warn, as they should
root = ET.parse(sys.argv[1]).getroot()
checked, failures = 0, []
for prop in root.iter():
    if not prop.tag.endswith("VectorProperty") or prop.tag.startswith("String"):
        continue
    name = prop.get("name")
    if name in VIEW_ONLY:
        continue
    kind = owner(name)
    if kind is None:
        failures.append("%s: no pass has Get%s" % (name, name))
        continue
    number = int if prop.tag.startswith("Int") else float
    default = values(prop.get("default_values", ""), number)
    actual = read(kind(), name)
    if [float(v) for v in default] != actual:
        failures.append("%s: XML default %s, %s's %s" % (name, default, kind.__name__, actual))
    checked += 1
    domain = prop.find("DoubleRangeDomain") if number is float else prop.find("IntRangeDomain")
    if domain is None:
        continue
    n = len(default)
    huge = 2**30 if number is int else 1e300
    low, high = clamp_of(kind, name, -huge, n), clamp_of(kind, name, huge, n)
    xml_min = values(domain.get("min", ""), number)
    xml_max = values(domain.get("max", ""), number)
    if xml_min and [float(v) for v in xml_min] != low:
        failures.append("%s: XML min %s, the pass's %s" % (name, xml_min, low))
    if xml_max and any(float(x) > h for x, h in zip(xml_max, high)):
        failures.append("%s: XML max %s beyond the pass's %s" % (name, xml_max, high))
    print("%-22s default %-16s pass range [%s, %s], XML [%s, %s]" % (
        name, default, low[0], high[0], xml_min[0] if xml_min else "-",
        xml_max[0] if xml_max else "-"))

print("%d properties checked against the passes" % checked)
if failures:
    print("\n".join(failures))
    sys.exit(1)
assert checked >= 20, checked  # the XML was read
print("TestViewProperties passed")
