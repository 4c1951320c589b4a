#!/usr/bin/env python3
"""Accuracy where the method is weak, measured: scattering-only images of cases that
stress the prefiltered method (the light near the view direction, in front of the camera and
behind it; a thick medium; the built-in scenes) against a converged ray-marched reference.

    pss_accuracy.py --bin build/vtk9.1/bin --out accuracy [--cases a,b] [--configs x,y]
        [--size WxH] [--bound CASE:CONFIG:MAX ...] [--bound-rel CASE:CONFIG:MAX ...]
        [--ordered CONFIG,CONFIG,...] [--worse CASE:CONFIG:THAN:FACTOR ...]

As a test (ctest Rendering.Accuracy.epipole, .thick, .presets, .scans, .grazing), it exits 1
when a shadow error exceeds its --bound or a relative RMSE its --bound-rel, when a config of --ordered is more accurate than one before it on a case
(Fast, Balanced, Accurate must not be), or when CONFIG is not worse than THAN by FACTOR
(--worse: the remedy measurably matters).

For every case and configuration it prints and writes (results.csv, report.md):
- "rel": the RMSE relative to the reference's RMS (pss-compare's relative_rmse);
- "shadow": the RMSE divided by the RMS of the shadow signal (the unshadowed reference minus
  the shadowed one), so 1.0 means the shafts are as wrong as they are strong.
The reference is ray marching at 2048 steps over a 4096^2 shadow map (its own error against
the analytic spheres is under 0.05% rel).
"""
import argparse
import csv
import math
import os
import subprocess
import sys
import time

SIZE = "320x180" # --size

# Camera for the cases that look into the light: from low over the spheres' ground, slightly up.
INTO_CAMERA = ["--camera-position", "0,1.5,11", "--camera-focal-point", "0,4,-10"]


def rotate_y(v, degrees):
    a = math.radians(degrees)
    return (v[0] * math.cos(a) + v[2] * math.sin(a), v[1], -v[0] * math.sin(a) + v[2] * math.cos(a))


def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return tuple(c / n for c in v)


def light_near_view(degrees, behind):
    """The spheres, the light `degrees` off the view direction: travelling with the view
    (behind the camera, the shafts recede to the anti-epipole) or against it (looking into the
    light, the shafts come towards the camera)."""
    if behind:
        view = normalize((0.0, 1.0 - 4.0, 0.0 - 11.0))  # the spheres' own camera
        travel = rotate_y(view, degrees)
        camera = []
    else:
        view = normalize((0.0, 4.0 - 1.5, -10.0 - 11.0))
        travel = rotate_y(tuple(-c for c in view), degrees)
        camera = INTO_CAMERA
    return ["--scene", "spheres"] + camera + ["--light-direction", "%.6f,%.6f,%.6f" % travel]


# The Stanford bunny, a scan nobody tuned the method for (Debian's glmark2-data, which ./pss
# installs), over pss-render's staged floor; its staged camera looks along (-0.3, -0.1, -1.5).
BUNNY = "/usr/share/glmark2/models/bunny.obj"
BUNNY_VIEW = normalize((-0.3, -0.1, -1.5))


def grazing_floor(path):
    """A cone and a sphere on a floor of one quad (60 x 60, the objects about 1 across), as a
    user's script builds them from VTK's sources, written as OBJ: seen from low over the floor,
    the view rays end on it at a grazing angle, where a shadow map's receiver shadows itself."""
    vertices, faces = [], []

    def vertex(x, y, z):
        vertices.append((x, y, z))
        return len(vertices)

    n = 48
    apex, base = vertex(-1.0, 1.0, 0.0), vertex(-1.0, 0.0, 0.0)
    rim = [vertex(-1.0 + 0.5 * math.cos(2 * math.pi * k / n), 0.0,
                  0.5 * math.sin(2 * math.pi * k / n)) for k in range(n)]
    for k in range(n):
        faces += [(apex, rim[(k + 1) % n], rim[k]), (base, rim[k], rim[(k + 1) % n])]
    rings = [[vertex(1.0 + 0.5 * math.sin(math.pi * i / 24) * math.cos(2 * math.pi * k / n),
                     0.5 + 0.5 * math.cos(math.pi * i / 24),
                     0.5 + 0.5 * math.sin(math.pi * i / 24) * math.sin(2 * math.pi * k / n))
              for k in range(n)] for i in range(25)]
    for i in range(24):
        for k in range(n):
            a, b = rings[i][k], rings[i][(k + 1) % n]
            c, d = rings[i + 1][(k + 1) % n], rings[i + 1][k]
            faces += [(a, b, c), (a, c, d)]
    quad = [vertex(-30, 0, -30), vertex(30, 0, -30), vertex(30, 0, 30), vertex(-30, 0, 30)]
    faces += [(quad[0], quad[2], quad[1]), (quad[0], quad[3], quad[2])]
    with open(path, "w") as f:
        f.writelines("v %g %g %g\n" % v for v in vertices)
        f.writelines("f %d %d %d\n" % t for t in faces)
    return path


def bunny_light_behind(degrees):
    """The bunny, the light travelling with its staged camera's view, `degrees` below it."""
    down = (0.0, -1.0, 0.0)
    along = sum(a * b for a, b in zip(down, BUNNY_VIEW))
    perpendicular = normalize(tuple(d - along * v for d, v in zip(down, BUNNY_VIEW)))
    a = math.radians(degrees)
    travel = tuple(v * math.cos(a) + p * math.sin(a) for v, p in zip(BUNNY_VIEW, perpendicular))
    return ["--scene", BUNNY, "--light-direction", "%.6f,%.6f,%.6f" % travel]


GRAZING = ["--floor", "none", "--camera-position", "0,0.7,8", "--camera-focal-point", "0,0.3,0",
           "--light-direction", "-1,-3,-2"]

CASES = {
    "spheres": ["--scene", "spheres"],
    "scaffold": ["--scene", "scaffold"],
    "colonnade": ["--scene", "colonnade"],
    "forest": ["--scene", "forest"],
    "plume": ["--scene", "plume"],
    "front-1": light_near_view(1, False),
    "front-3": light_near_view(3, False),
    "front-10": light_near_view(10, False),
    "behind-1": light_near_view(1, True),
    "behind-3": light_near_view(3, True),
    "behind-10": light_near_view(10, True),
    # sigma_t times the camera distance about 7 (the spheres' camera is 11.4 from the focus).
    "thick": ["--scene", "spheres", "--extinction", "0.6"],
    "thick-front": light_near_view(10, False) + ["--extinction", "0.6"],
    "thick-behind": light_near_view(10, True) + ["--extinction", "0.6"],
    "bunny": ["--scene", BUNNY],
    # The light behind the camera, 10 degrees below the view (1 and 3: nearer the
    # anti-epipole): the bunny's shadow recedes over the floor towards the anti-epipole.
    "bunny-behind": bunny_light_behind(10),
    "bunny-behind-1": bunny_light_behind(1),
    "bunny-behind-3": bunny_light_behind(3),
    "grazing": ["--scene", "{grazing}"] + GRAZING,
}

CONFIGS = {
    "default": [],
    "fast": ["--preset", "fast"],
    "balanced": ["--preset", "balanced"],
    "accurate": ["--preset", "accurate"],
    "M16-nosupp": ["--no-ringing-suppression"],
    "M32-nosupp": ["--coefficients", "32", "--no-ringing-suppression"],
    "M64-nosupp": ["--coefficients", "64", "--no-ringing-suppression"],
    "no-disc": ["--epipole-disc", "0"],
    "no-pieces": ["--max-pieces", "1"],
    "paper": ["--ringing-suppression", "--no-lanczos", "--depth-offset", "0", "--max-pieces", "1"],
    "raymarch64": ["--method", "raymarch", "--steps", "64"],
    "raymarch512": ["--method", "raymarch", "--steps", "512"],
    "minmax": ["--method", "minmax"],
    "minmax-linear": ["--method", "minmax", "--rectification", "linear"],
    "minmax-reprojection": ["--method", "minmax", "--rectification", "reprojection"],
}

REFERENCE = ["--method", "raymarch", "--steps", "2048", "--shadow-map", "4096x4096"]


class Study:
    def __init__(self, args):
        self.size = args.size
        self.render_exe = os.path.join(args.bin, "pss-render")
        self.compare_exe = os.path.join(args.bin, "pss-compare")
        self.images = os.path.join(args.out, "images")
        os.makedirs(self.images, exist_ok=True)
        self.started = time.time()

    def render(self, name, case, options):
        out = os.path.join(self.images, name + ".exr")
        cmd = [self.render_exe, "--size", self.size, "--scattering-only", "--output", out] + case + \
            options
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError("%s failed:\n%s%s" % (" ".join(cmd), r.stdout, r.stderr))
        return out

    def compare(self, image, reference):
        out = subprocess.run([self.compare_exe, image, reference], capture_output=True,
                             text=True, check=True).stdout.split()
        return dict(zip(out[0::2], (float(v) for v in out[1::2])))

    def progress(self, text):
        print("[accuracy %5.0fs] %s" % (time.time() - self.started, text), file=sys.stderr,
              flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bin", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--cases", default=",".join(CASES))
    p.add_argument("--configs", default=",".join(CONFIGS))
    p.add_argument("--extra", default="", help="options added to every prefiltered run")
    p.add_argument("--size", default=SIZE)
    p.add_argument("--bound", action="append", default=[])
    p.add_argument("--bound-rel", action="append", default=[])
    p.add_argument("--ordered", default="")
    p.add_argument("--worse", action="append", default=[])
    args = p.parse_args()
    study = Study(args)
    rows = []
    scene_files = {"grazing": os.path.join(args.out, "grazing-floor.obj")}
    for case in args.cases.split(","):
        options = [o.format(**scene_files) for o in CASES[case]]
        if case == "grazing":
            grazing_floor(scene_files["grazing"])
        if BUNNY in options and not os.path.exists(BUNNY):
            sys.exit("%s: missing (Debian's glmark2-data; ./pss deps installs it)" % BUNNY)
        ref = study.render(case + "-reference", options, REFERENCE)
        unshadowed = study.render(case + "-unshadowed", options, REFERENCE + ["--no-shadows"])
        signal = study.compare(unshadowed, ref)["rmse"]
        for config in args.configs.split(","):
            extra = CONFIGS[config]
            if "raymarch" not in config and args.extra:
                extra = extra + args.extra.split()
            image = study.render(case + "-" + config, options, extra)
            c = study.compare(image, ref)
            row = {"case": case, "config": config, "relative_rmse": c["relative_rmse"],
                   "shadow": c["rmse"] / signal if signal > 0 else float("nan"),
                   "signal_rms": signal}
            rows.append(row)
            study.progress("%-12s %-12s rel %.4f shadow %.3f" % (case, config,
                                                               row["relative_rmse"], row["shadow"]))
    with open(os.path.join(args.out, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    configs = args.configs.split(",")
    lines = ["| case | " + " | ".join(configs) + " |", "|---" * (len(configs) + 1) + "|"]
    for case in args.cases.split(","):
        cells = []
        for config in configs:
            r = next(r for r in rows if r["case"] == case and r["config"] == config)
            cells.append("%.2f%%, %.3f" % (100 * r["relative_rmse"], r["shadow"]))
        lines.append("| %s | %s |" % (case, " | ".join(cells)))
    report = "rel. RMSE, shadow (error / shadow signal), %s, against ray marching at 2048 steps " \
             "(4096^2 map)\n\n" % args.size + "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "report.md"), "w") as f:
        f.write(report)
    print(report)
    sys.exit(1 if check(args, rows) else 0)


def check(args, rows):
    """The test verdicts; returns the number of failures."""
    shadow = {(r["case"], r["config"]): r["shadow"] for r in rows}
    rel = {(r["case"], r["config"]): r["relative_rmse"] for r in rows}
    failures = 0

    def verdict(ok, text):
        nonlocal failures
        print("%s: %s" % ("ok" if ok else "FAILED", text))
        failures += 0 if ok else 1

    for spec in args.bound:
        case, config, bound = spec.split(":")
        value = shadow[(case, config)]
        verdict(value <= float(bound), "%s %s shadow %.3f <= %s" % (case, config, value, bound))
    for spec in args.bound_rel:
        case, config, bound = spec.split(":")
        value = rel[(case, config)]
        verdict(value <= float(bound), "%s %s rel %.4f <= %s" % (case, config, value, bound))
    if args.ordered:
        order = args.ordered.split(",")
        for case in args.cases.split(","):
            values = [shadow[(case, c)] for c in order]
            verdict(all(a >= b for a, b in zip(values, values[1:])),
                    "%s: %s" % (case, " >= ".join("%s %.3f" % (c, v) for c, v in zip(order, values))))
    for spec in args.worse:
        case, config, than, factor = spec.split(":")
        a, b = shadow[(case, config)], shadow[(case, than)]
        verdict(a >= float(factor) * b, "%s: %s %.3f >= %s x %s %.3f" % (case, config, a, factor, than, b))
    return failures


if __name__ == "__main__":
    main()
