#!/usr/bin/env python3
"""Byte for byte: the images of two pss-render builds over the sanitized sweep's configurations
(every method, preset, rectification, N 1-4, the four bench scenes, spot, point, two lights,
the epipole on screen, a parallel camera, volumes graded and threshold). A change meant to keep
behaviour (a refactoring) must leave every image as it was.

    pss_identical.py OLD_PSS_RENDER NEW_PSS_RENDER WORKDIR [--size WxH]

Each configuration renders with both builds: the composited image as PNG (compared byte for
byte) and the in-scattered term alone as OpenEXR (32-bit float, the stricter of the two;
compared pixel for pixel by pss-compare beside NEW_PSS_RENDER, as its header holds the time it
was written). Prints each configuration that differs and the counts; exits 1 if any does. A
configuration whose flags OLD does not know (it exits 2, a bad flag: a feature added since) is
skipped and counted.
"""
import argparse
import filecmp
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Sanitizers"))
from sweep_render import cases  # noqa: E402


class UnknownFlags(Exception):
    pass


def render(exe, flags, out):
    run = subprocess.run([exe] + flags + ["--output", out], capture_output=True, text=True,
                         errors="replace")
    if run.returncode == 2:
        raise UnknownFlags(run.stderr.strip())
    if run.returncode != 0:
        raise RuntimeError("%s %s: exit %d\n%s" % (exe, " ".join(flags), run.returncode, run.stderr))


def same_pixels(compare, a, b):
    """EXR: every pixel equal (pss-compare's largest difference 0)."""
    out = subprocess.run([compare, a, b], capture_output=True, text=True, check=True).stdout.split()
    values = dict(zip(out[0::2], out[1::2]))
    return float(values["max"]) == 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("workdir")
    parser.add_argument("--size", default="320x180")
    opts = parser.parse_args()
    os.makedirs(opts.workdir, exist_ok=True)
    compare = os.path.join(os.path.dirname(os.path.abspath(opts.new)), "pss-compare")
    started = time.time()
    differ, skipped, compared = [], [], 0
    runs = cases()
    for i, (name, flags) in enumerate(runs):
        if "--output-ext" in flags:  # the sweep's EXR-only case: the scattering-only run has it
            at = flags.index("--output-ext")
            flags = flags[:at] + flags[at + 2:]
        flags = flags + ["--size", opts.size]
        if "--scattering-only" in flags:
            outputs = [("exr", flags)]
        else:
            outputs = [("png", flags), ("exr", flags + ["--scattering-only"])]
        same = True
        try:
            render(opts.old, outputs[0][1], os.path.join(opts.workdir, "old.%s" % outputs[0][0]))
        except UnknownFlags as e:
            skipped.append(name)
            print("[%d/%d] %s: skipped, the old build refuses it (%s)" % (i + 1, len(runs), name, e),
                  flush=True)
            continue
        for ext, f in outputs:
            a = os.path.join(opts.workdir, "old.%s" % ext)
            b = os.path.join(opts.workdir, "new.%s" % ext)
            render(opts.old, f, a)
            render(opts.new, f, b)
            compared += 1
            equal = same_pixels(compare, a, b) if ext == "exr" else filecmp.cmp(a, b, shallow=False)
            same = same and equal
        if not same:
            differ.append(name)
        print("[%d/%d] %s: %s" % (i + 1, len(runs), name, "same" if same else "DIFFERS"), flush=True)
    print("%d configurations, %d images compared in %.0f s: %d differ%s; %d skipped%s"
          % (len(runs), compared, time.time() - started, len(differ),
             (": " + ", ".join(differ)) if differ else "", len(skipped),
             (" (" + ", ".join(skipped) + ")") if skipped else ""))
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
