"""Every input tried: pss-render under random flags, seeded and bounded.

Each case is a random set of flags: valid values, values at and just past each range,
malformed numbers and words, and combinations of them, on a small frame. What must hold for
every case: no crash (a signal), no hang (a time-out), no non-finite pixel (pss-render checks
its own output and exits 3), and a refusal (exit 2) is one message naming a flag. The counts
are printed at the end.

    fuzz_render.py PSS_RENDER WORKDIR [--cases N] [--seed S] [--timeout SECONDS]

ctest runs it at its default size (a few minutes on 2 cores); `--cases 2000` is the longer run.
"""
import argparse
import os
import random
import subprocess
import sys

MALFORMED = ["", "nan", "-nan", "inf", "-inf", "1e400", "abc", "1,,2", ",", "1e", "0x10", "--", "1 2",
             "\u00e9", "9" * 40, "-0", "1e-400", " 3"]


def number(lo, hi, integer=False):
    """A value in [lo, hi], at an end, or just past one."""
    r = random.random()
    if r < 0.55:
        v = random.uniform(lo, hi)
    elif r < 0.75:
        v = random.choice((lo, hi))
    else:
        span = max(hi - lo, 1.0)
        v = random.choice((lo - 1e-3 * span, hi + 1e-3 * span, lo - 1, hi + 1, -hi, 10 * hi))
    return str(int(round(v))) if integer else "%.6g" % v


def vector(n, lo, hi):
    return ",".join(number(lo, hi) for _ in range(n))


def choice(*words):
    return lambda: random.choice(words + ("bogus",))


# Each flag: a function that returns its value (None: a switch).
FLAGS = {
    "--scene": choice("spheres", "scaffold", "colonnade", "forest:20", "plume"),
    "--size": lambda: "%sx%s" % (number(1, 96, True), number(1, 64, True)),
    "--camera-position": lambda: vector(3, -12, 12),
    "--camera-focal-point": lambda: vector(3, -3, 3),
    "--camera-view-up": lambda: vector(3, -1, 1),
    "--camera-view-angle": lambda: number(0, 180),
    "--clipping-range": lambda: "%s,%s" % (number(0, 1), number(1, 100)),
    "--parallel-projection": None,
    "--light-direction": lambda: vector(3, -1, 1),
    "--light-intensity": lambda: number(0, 10),
    "--light-color": lambda: vector(3, 0, 1),
    "--light-type": choice("directional", "spot", "point"),
    "--light-position": lambda: vector(3, -6, 6),
    "--light-focal-point": lambda: vector(3, -2, 2),
    "--light-cone-angle": lambda: number(0, 180),
    "--light-exponent": lambda: number(0, 50),
    "--light-attenuation": lambda: vector(3, 0, 2),
    "--add-light": lambda: random.choice((
        "spot position=%s focal-point=0,0,0 cone-angle=%s intensity=%s" % (vector(3, -5, 5), number(0, 90), number(0, 5)),
        "point position=%s attenuation=%s" % (vector(3, -5, 5), vector(3, 0, 1)),
        "directional direction=%s color=%s" % (vector(3, -1, 1), vector(3, 0, 1)),
        "laser", "spot position")),
    "--optical-depth": lambda: number(0, 20),
    "--extinction": lambda: number(0, 5),
    "--scene-scale": lambda: random.choice(("1e-12", "1e12", "1e-13", "1e13", number(0.001, 1000))),
    "--albedo": lambda: number(0, 1),
    "--anisotropy": lambda: number(-1, 1),
    "--max-distance": lambda: number(0, 100),
    "--scattering-scale": lambda: number(0, 10),
    "--image-sample-distance": lambda: number(1, 8, True),
    "--method": choice("prefiltered", "minmax", "raymarch"),
    "--coefficients": lambda: random.choice(("4", "8", "16", "32", "64", number(1, 128, True))),
    "--shadow-map": lambda: "%sx%s" % (number(1, 2048, True), number(1, 2048, True)),
    "--precision": choice("8", "16", "32"),
    "--regions": lambda: number(1, 64, True),
    "--steps": lambda: number(1, 512, True),
    "--no-shadows": None,
    "--ringing-suppression": None,
    "--no-ringing-suppression": None,
    "--depth-offset": lambda: number(0, 1),
    "--no-lanczos": None,
    "--max-pieces": lambda: number(1, 16, True),
    "--rectification": choice("auto", "linear", "reprojection"),
    "--epipole-disc": lambda: number(0, 30),
    "--epipole-steps": lambda: number(1, 256, True),
    "--preset": choice("fast", "balanced", "accurate"),
    "--quality": choice("adaptive", "fixed"),
    "--no-timed-choice": None,
    "--volume": None,
    "--volume-opacity": lambda: number(0, 1),
    "--height-fog": lambda: random.choice((number(0, 10), "%s,%s" % (number(0, 10), number(-5, 5)))),
    "--medium": choice("smoke:8", "smoke:1", "smoke:600", "plume", "no-such.vti"),
    "--medium-array": choice("smoke", "density", "nothing"),
    "--medium-scale": lambda: number(0, 100),
    "--volume-shadows": choice("graded", "threshold", "off"),
    "--volume-shadow-threshold": lambda: number(0.001, 1),
    "--hierarchy-steps": None,
    "--scattering-only": None,
    "--frames": lambda: number(1, 3, True),
    "--up": choice("x", "y", "z"),
    "--floor": choice("under", "none"),
    "--bogus": None,
}


def write_mesh(path):
    """A user's file: a small tetrahedron-studded slab as ASCII PLY."""
    points = [(-2, 0, -2), (2, 0, -2), (2, 0, 2), (-2, 0, 2), (0, 1.5, 0), (-1, 0.4, 1), (1, 0.6, -1)]
    faces = [(0, 1, 2), (0, 2, 3), (0, 1, 4), (1, 2, 4), (2, 3, 4), (3, 0, 4), (5, 6, 4)]
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
                "property float z\nelement face %d\nproperty list uchar int vertex_indices\nend_header\n"
                % (len(points), len(faces)))
        f.writelines("%g %g %g\n" % p for p in points)
        f.writelines("3 %d %d %d\n" % t for t in faces)


def random_case(mesh):
    """A scene at a small size and 1 to 5 more flags, some values malformed."""
    scene = random.choice(("spheres", "spheres", "colonnade", "forest:20", "scaffold", "plume", mesh, mesh))
    args = ["--scene", scene, "--size", random.choice(("48x27", "64x36", "33x17"))]
    if scene == "plume" and random.random() < 0.5:
        args.append("--volume")
    for flag in random.sample(sorted(FLAGS), random.randint(1, 5)):
        value = FLAGS[flag]
        args.append(flag)
        if value is not None:
            args.append(random.choice(MALFORMED) if random.random() < 0.12 else value())
    if "--scattering-only" in args:
        args += ["--output-ext", ".exr"]
    return args


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("render")
    parser.add_argument("workdir")
    parser.add_argument("--cases", type=int, default=int(os.environ.get("PSS_FUZZ_CASES", "120")))
    parser.add_argument("--seed", type=int, default=int(os.environ.get("PSS_FUZZ_SEED", "43")))
    parser.add_argument("--timeout", type=float, default=120.0)
    opts = parser.parse_args()
    random.seed(opts.seed)
    os.makedirs(opts.workdir, exist_ok=True)
    mesh = os.path.join(opts.workdir, "user-mesh.ply")
    write_mesh(mesh)
    counts = {"rendered": 0, "refused": 0}
    failures = []
    reasons = {}
    for case in range(opts.cases):
        args = random_case(mesh)
        ext = ".png"
        if "--output-ext" in args:
            at = args.index("--output-ext")
            ext = args[at + 1]
            del args[at:at + 2]
        args += ["--output", os.path.join(opts.workdir, "fuzz%s" % ext)]
        shown = " ".join(repr(a) if (" " in a or not a) else a for a in args)
        try:
            run = subprocess.run([opts.render] + args, capture_output=True, text=True,
                                 errors="replace", timeout=opts.timeout)
        except subprocess.TimeoutExpired:
            failures.append("case %d hung (over %g s): pss-render %s" % (case, opts.timeout, shown))
            continue
        rc = run.returncode
        if rc == 0:
            counts["rendered"] += 1
        elif rc == 2:
            lines = [l for l in run.stderr.splitlines() if l.startswith("pss-render: error:")]
            if len(lines) != 1 or "--" not in lines[0]:
                failures.append("case %d: a refusal must be one message naming a flag: pss-render %s\n%s"
                                % (case, shown, run.stderr))
            counts["refused"] += 1
            flag = lines[0].split()[2].rstrip(":,") if lines and len(lines[0].split()) > 2 else "?"
            reasons[flag] = reasons.get(flag, 0) + 1
        elif rc == 3:
            failures.append("case %d: non-finite pixels: pss-render %s\n%s" % (case, shown, run.stderr[-2000:]))
        else:
            what = "signal %d" % -rc if rc < 0 else "exit %d" % rc
            failures.append("case %d: %s: pss-render %s\n%s" % (case, what, shown, run.stderr[-2000:]))
    print("fuzz (seed %d): %d cases, %d rendered, %d refused, %d failed (crash, hang, NaN or a bad refusal)"
          % (opts.seed, opts.cases, counts["rendered"], counts["refused"], len(failures)))
    for f in failures:
        print(f)
    print("refusals by flag:", ", ".join("%s %d" % kv for kv in sorted(reasons.items(), key=lambda kv: -kv[1])))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
