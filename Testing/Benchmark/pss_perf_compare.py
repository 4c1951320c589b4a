#!/usr/bin/env python3
"""Two builds of pss-render timed side by side: the same frame, the builds in turns.

    pss_perf_compare.py --old BIN --new BIN [--rounds N] [--label-old REV]
                        [--this-tree-only "FLAGS"] [-- RENDER ARGS]

Each round runs both builds once, the order swapped every round (the second run of a pair
was measured faster on a shared machine, whichever build it was). Prints, per stage, the
median over the rounds of each build's per-run median and their ratio new / old. The machine
is shared and noisy: the ratio is what to read, not the absolute times.
"""
import argparse
import os
import re
import shlex
import statistics
import subprocess
import sys
import tempfile

DEFAULT_FRAME = ["--scene", "forest", "--size", "1920x1080", "--preset", "balanced",
                 "--extinction", "0.0124159", "--frames", "3"]
STAGE = re.compile(r"^stage (.+?)\s+([0-9.]+) ms")


def run(binary, args, output):
    command = [os.path.join(binary, "pss-render")] + args + ["--timing", "--output", output]
    # Each build's own libraries first: both builds name them alike, and LD_LIBRARY_PATH
    # outranks the binaries' RUNPATH.
    env = dict(os.environ)
    own = os.path.join(os.path.dirname(os.path.abspath(binary)), "lib")
    inherited = env.get("LD_LIBRARY_PATH")
    env["LD_LIBRARY_PATH"] = own + (":" + inherited if inherited else "")
    result = subprocess.run(command, capture_output=True, text=True, env=env)
    if result.returncode != 0:
        sys.exit("pss_perf_compare: %s failed (%d):\n%s" % (" ".join(command), result.returncode,
                                                             result.stderr))
    stages = {}
    for line in result.stdout.splitlines():
        match = STAGE.match(line)
        if match:
            stages[match.group(1)] = float(match.group(2))
    if "total" not in stages:
        sys.exit("pss_perf_compare: no timing in the output of %s" % " ".join(command))
    return stages


def main():
    argv = sys.argv[1:]
    render_args = DEFAULT_FRAME
    if "--" in argv:
        split = argv.index("--")
        argv, render_args = argv[:split], argv[split + 1:]
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--old", required=True, help="bin folder of the build compared against")
    parser.add_argument("--new", required=True, help="bin folder of this checkout's build")
    parser.add_argument("--label-old", default="old")
    parser.add_argument("--rounds", type=int, default=4)
    parser.add_argument("--this-tree-only", default="",
                        help="flags for this tree's build alone (ones the older build lacks)")
    args = parser.parse_args(argv)
    if args.rounds < 1:
        parser.error("--rounds must be at least 1")

    times = {"old": [], "new": []}
    with tempfile.TemporaryDirectory() as scratch:
        for r in range(args.rounds):
            order = ("old", "new") if r % 2 == 0 else ("new", "old")
            for build in order:
                extra = shlex.split(args.this_tree_only) if build == "new" else []
                stages = run(getattr(args, build), render_args + extra,
                             os.path.join(scratch, "%s-%d.png" % (build, r)))
                times[build].append(stages)
                print("round %d/%d %-3s total %9.1f ms" % (r + 1, args.rounds, build,
                                                           stages["total"]), file=sys.stderr)

    names = []  # every stage either build reported, in the order first seen
    for t in times["new"] + times["old"]:
        names += [n for n in t if n != "total" and n not in names]
    names.append("total")
    also = "; this tree also " + args.this_tree_only if args.this_tree_only else ""
    print("frame: pss-render %s%s" % (" ".join(render_args), also))
    print("%d rounds, the builds in turns; medians over the rounds, ms" % args.rounds)
    print("%-16s %12s %12s %8s" % ("stage", args.label_old, "this tree", "ratio"))
    for name in names:
        old = [t[name] for t in times["old"] if name in t]
        new = [t[name] for t in times["new"] if name in t]
        if not old or not new:
            print("%-16s %12s %12s %8s" % (name, "%.1f" % statistics.median(old) if old else "-",
                                            "%.1f" % statistics.median(new) if new else "-", "-"))
            continue
        mo, mn = statistics.median(old), statistics.median(new)
        ratio = "%.2f" % (mn / mo) if mo > 0 else "-"
        print("%-16s %12.1f %12.1f %8s" % (name, mo, mn, ratio))


if __name__ == "__main__":
    main()
