"""The ParaView view's XML against the passes it forwards to (and the tuning knobs' settings): every default equal to each
pass's own, every range's minimum the pass's and its maximum within the pass's (the slider's
span may be the useful part of the range, never more), every enumeration value accepted, and
each enumeration's entries the pass's constants of their meaning (the Preset's its QUALITY_
values, ExtinctionMode's, VolumeShadowMode's and Rectification's theirs).
The passes' ranges are read by setting a value far outside and reading back the clamp. The
view's own properties (its sun, method, preset and light file) are checked by the plugin tests.

    TestViewProperties.py LightScatteringView.xml
"""
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkCommonCore import vtkObject
from prefilteredscattering import (vtkMinMaxScatteringPass, vtkPrefilterSettings,
                                   vtkPrefilteredScatteringPass, vtkRayMarchedScatteringPass,
                                   vtkScatteringMedium)

# The view's own, or set on the passes in other terms: SetScatteringOnly is the passes'
# OutputMode (IMAGE or IN_SCATTERING), SetLightTextureFileName the first light's LIGHT_TEXTURE.
VIEW_ONLY = {"SetScatteringMethod", "SetPreset", "SetSunEnabled", "SetSunDirection",
             "SetSunIntensity", "SetSunColor", "SetLightTextureFileName", "SetScatteringOnly"}
# The tuning knobs reach the rectified methods as a vtkPrefilterSettings, which checks them;
# the medium's properties reach the one vtkScatteringMedium the passes share.
PASSES = [vtkPrefilteredScatteringPass, vtkRayMarchedScatteringPass, vtkMinMaxScatteringPass,
          vtkPrefilterSettings, vtkScatteringMedium]


def owners(name):
    """The passes the view forwards @p name to: each that has it."""
    return [kind for kind in PASSES if hasattr(kind, "Get" + name)]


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
# The view's Preset is the pass's Quality: each entry's value is the pass's QUALITY_ of its name.
for prop in root.iter("IntVectorProperty"):
    if prop.get("command") != "SetPreset":
        continue
    for entry in prop.iter("Entry"):
        expected = getattr(vtkPrefilteredScatteringPass, "QUALITY_" + entry.get("text").upper(), None)
        checked += 1
        if expected is None or int(entry.get("value")) != expected:
            failures.append("Preset %s: value %s, the pass's QUALITY_%s is %s"
                            % (entry.get("text"), entry.get("value"), entry.get("text").upper(), expected))
# The other enumerations: each entry's value is the pass's constant of that meaning.
ENUMERATIONS = {
    "SetExtinctionMode": {"Relative to the scene": "EXTINCTION_RELATIVE",
                          "Per world unit": "EXTINCTION_ABSOLUTE"},
    "SetDensityMode": {"Homogeneous": "DENSITY_HOMOGENEOUS", "Height fog": "DENSITY_HEIGHT_FOG",
                       "Density volume": "DENSITY_VOLUME"},
    "SetVolumeShadowMode": {"Threshold": "VOLUME_SHADOWS_THRESHOLD",
                            "Graded": "VOLUME_SHADOWS_GRADED", "Off": "VOLUME_SHADOWS_OFF"},
    "SetRectification": {"Auto": "RECTIFICATION_AUTO", "Linear": "RECTIFICATION_LINEAR",
                         "Reprojection": "RECTIFICATION_REPROJECTION"},
}
for prop in root.iter("IntVectorProperty"):
    names = ENUMERATIONS.get(prop.get("command"))
    if names is None:
        continue
    for entry in prop.iter("Entry"):
        constant = names.get(entry.get("text"))
        for kind in owners(prop.get("command")[len("Set"):]):
            expected = getattr(kind, constant, None) if constant else None
            checked += 1
            if expected is None or int(entry.get("value")) != expected:
                failures.append("%s %s: value %s, %s's %s is %s" % (
                    prop.get("name"), entry.get("text"), entry.get("value"), kind.__name__,
                    constant, expected))
for prop in root.iter():
    if not prop.tag.endswith("VectorProperty") or prop.tag.startswith("String") or \
            prop.get("information_only") == "1":
        continue
    command = prop.get("command")
    if command in VIEW_ONLY:
        continue
    name = command[len("Set"):]
    kinds = owners(name)
    if not kinds:
        failures.append("%s: no pass has Get%s" % (command, name))
        continue
    number = int if prop.tag.startswith("Int") else float
    default = values(prop.get("default_values", ""), number)
    domain = prop.find("DoubleRangeDomain") if number is float else prop.find("IntRangeDomain")
    enumeration = prop.find("EnumerationDomain")
    for kind in kinds:
        actual = read(kind(), name)
        if [float(v) for v in default] != actual:
            failures.append("%s: XML default %s, %s's %s" % (name, default, kind.__name__, actual))
        checked += 1
        if enumeration is not None:
            for entry in enumeration.findall("Entry"):
                value = int(entry.get("value"))
                if clamp_of(kind, name, value, 1) != [float(value)]:
                    failures.append("%s: %s refuses the XML's entry %s"
                                    % (name, kind.__name__, value))
        if domain is None:
            continue
        n = len(default)
        huge = 2**30 if number is int else 1e300
        low, high = clamp_of(kind, name, -huge, n), clamp_of(kind, name, huge, n)
        xml_min = values(domain.get("min", ""), number)
        xml_max = values(domain.get("max", ""), number)
        if xml_min and [float(v) for v in xml_min] != low:
            failures.append("%s: XML min %s, %s's %s" % (name, xml_min, kind.__name__, low))
        if xml_max and any(float(x) > h for x, h in zip(xml_max, high)):
            failures.append("%s: XML max %s beyond %s's %s" % (name, xml_max, kind.__name__, high))
        print("%-22s %-30s default %-12s range [%s, %s], XML [%s, %s]" % (
            name, kind.__name__, default, low[0], high[0], xml_min[0] if xml_min else "-",
            xml_max[0] if xml_max else "-"))

print("%d property and pass pairs checked" % checked)
if failures:
    print("\n".join(failures))
    sys.exit(1)
assert checked >= 30, checked  # the XML was read
print("TestViewProperties passed")
