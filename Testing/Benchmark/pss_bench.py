#!/usr/bin/env python3
"""The speed/accuracy trade, measured (./pss bench): renders the built-in scenes with
pss-render, compares each scattering-only image with a converged ray-marched reference through
pss-compare (OpenImageIO), and writes results.csv, report.md and plots into the output folder.

    pss_bench.py --bin build/vtk9.1/bin --out bench [--quick | --full] [--size WxH] [--frames N]

--quick: two scenes at 960x540, a reduced sweep (under ten minutes on a 2-core machine).
default: every scene at 960x540 and 1920x1080, the full sweep.  --full: also 3840x2160.
--size WxH: that screen size instead (e.g. --quick --size 1920x1080: the quick sweep there).
--scenes A,B: those scenes instead of the mode's (SCENES names them).
Times are medians over 20 frames (--frames) after a warm-up frame, per stage, from pss-render --timing
(GL timer queries on a GPU; on a software rasterizer glFinish and the wall clock, for every row).
--errors-from CSV: times only, each configuration's error read from a run of the same sweep on
another machine (the GPU bundle's run.sh: the error does not depend on the device).
"""
import argparse
import csv
import json
import math
import os
import platform
import re
import subprocess
import sys
import time

FRAMES = 20

# The bench's scenes: pss-render's built-in scene and the light it is lit by. The spot and the
# point light are the spheres under VTK's positional lights, inverse-square, the point light
# among the spheres (where a uniform march misses the falloff's peak).
SCENES = {
    "spheres": ("spheres", []),
    "scaffold": ("scaffold", []),
    "colonnade": ("colonnade", []),
    "forest": ("forest", []),
    "spot": ("spheres", ["--light-type", "spot", "--light-position", "0.5,4.5,0.5",
                         "--light-cone-angle", "30", "--light-exponent", "2",
                         "--light-attenuation", "0,0,1", "--light-intensity", "20"]),
    "point": ("spheres", ["--light-type", "point", "--light-position", "1.5,2.2,-0.8",
                          "--light-attenuation", "0,0,1", "--light-intensity", "5"]),
    # The scaffold in a height fog at its default scale height (a quarter of its height).
    "scaffold-fog": ("scaffold", ["--height-fog", "0"]),
    # The scaffold in the procedural smoke over its bounds (a density volume of 64^3 points,
    # density 1 the relative medium's sigma_t).
    "scaffold-smoke": ("scaffold", ["--medium", "smoke"]),
}
POSITIONAL = ("spot", "point")
# The min-max march handles directional lights in a homogeneous medium only (it ray-marches
# the others): not swept there.
NO_MINMAX = POSITIONAL + ("scaffold-fog", "scaffold-smoke")


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bin", required=True, help="folder with pss-render and pss-compare")
    p.add_argument("--out", required=True)
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--quick", action="store_true")
    mode.add_argument("--full", action="store_true")
    p.add_argument("--size", help="one screen size WxH instead of the mode's")
    p.add_argument("--scenes", help="comma-separated scenes instead of the mode's: " +
                   " ".join(SCENES))
    p.add_argument("--no-scaling", action="store_true",
                   help="skip the scaling runs (screen, map and forest sizes)")
    p.add_argument("--frames", type=int, default=FRAMES, help="frames per timing (median)")
    p.add_argument("--errors-from", metavar="CSV",
                   help="time only: each configuration's error from CSV, a run of the same sweep "
                        "on another machine (the error does not depend on the device); no "
                        "references, images as PNG (the GPU bundle's run)")
    p.add_argument("--clock", choices=("auto", "timer query", "wall clock"), default="auto",
                   help="the stage clock for every row (auto: timer queries on a GPU)")
    return p.parse_args()


class Bench:
    def __init__(self, args):
        self.args = args
        self.frames = args.frames
        self.render_exe = os.path.join(args.bin, "pss-render")
        self.compare_exe = os.path.join(args.bin, "pss-compare")
        self.images = os.path.join(args.out, "images")
        os.makedirs(self.images, exist_ok=True)
        self.rows = []
        self.done = 0
        self.total = 0
        self.started = time.time()
        # One clock for every row, or a comparison measures the clocks: the GL timer queries
        # on a GPU; on a software rasterizer, whose queries miss compute work, each stage
        # bracketed by glFinish on the wall clock.
        self.clock = args.clock if args.clock != "auto" else \
            "timer query" if environment()["device"] == "GPU" else "wall clock"
        # Without references: the errors another machine measured for the same configurations.
        self.errors = {}
        if args.errors_from:
            with open(args.errors_from, newline="") as f:
                for r in csv.DictReader(f):
                    self.errors[(r["scene"], r["size"], r["method"], r["config"])] = r
        self.extension = ".png" if args.errors_from else ".exr"
        self.opengl = ""  # pss-render's "OpenGL:" line: vendor; renderer; version

    def progress(self, text):
        elapsed = time.time() - self.started
        print("[bench %3d/%d %5.0fs] %s" % (self.done, self.total, elapsed, text), file=sys.stderr,
              flush=True)

    def render(self, scene, size, method, options, name, frames=None):
        """One pss-render run: stage medians (ms), memory, and the EXR it wrote."""
        frames = self.frames if frames is None else frames
        out = os.path.join(self.images, name + self.extension)
        base, colon, suffix = scene.partition(":")
        builtin, light = SCENES[base]
        builtin += colon + suffix
        cmd = [self.render_exe, "--scene", builtin, "--size", size, "--method", method,
               "--scattering-only", "--output", out] + light + options
        if frames:
            cmd += ["--timing", "--frames", str(frames)]
        result = subprocess.run(cmd, capture_output=True, text=True)
        if result.returncode != 0:
            raise RuntimeError("%s failed:\n%s%s" % (" ".join(cmd), result.stdout, result.stderr))
        stages, memory = {}, 0
        for line in result.stdout.splitlines():
            m = re.match(r"stage (.+?)\s+[0-9.]+ ms\s+\(wall clock ([0-9.]+), timer query ([0-9.]+)\)",
                         line)
            if m:
                stages[m.group(1).strip()] = float(m.group(2 if self.clock == "wall clock" else 3))
            m = re.match(r"timer: .+?, median.*texture memory (\d+) bytes", line)
            if m:
                memory = int(m.group(1))
        if frames and not stages:
            raise RuntimeError("%s printed no stage times:\n%s" % (" ".join(cmd), result.stdout))
        stages["total"] = sum(stages.values())
        gl = re.search(r"^OpenGL: (.*)$", result.stdout, re.M)
        if gl:
            self.opengl = gl.group(1).strip()
        level = re.search(r"adaptive: (\w+)", result.stdout)
        distance = re.search(r"one ray per (\d+)x", result.stdout)
        steps = re.search(r"hierarchy steps per pixel: mean ([0-9.]+)", result.stdout)
        # What composited the image: the method's own, or what its timed choice kept.
        composite = "min-max march" if ", min-max march" in result.stdout else \
            "ray march" if ", ray marched" in result.stdout and method != "raymarch" else method
        return {"exr": out, "stages": stages, "timer": self.clock, "memory": memory,
                "linear": "linear rectification" in result.stdout, "composite": composite,
                "level": level.group(1) if level else "",
                "sample_distance": int(distance.group(1)) if distance else 1,
                "steps": float(steps.group(1)) if steps else float("nan")}

    def compare(self, image, reference):
        out = subprocess.run([self.compare_exe, image, reference], capture_output=True, text=True,
                             check=True).stdout.split()
        values = dict(zip(out[0::2], (float(v) for v in out[1::2])))
        return values

    def measure(self, scene, size, method, options, label, reference=None, signal=0.0):
        """One configuration; without a reference only its time (scaling runs)."""
        self.done += 1
        name = "%s-%s-%s-%s" % (scene.replace(":", ""), size, method, label)
        r = self.render(scene, size, method, options, name)
        nan = float("nan")
        known = self.errors.get((scene, size, method, label))
        c = self.compare(r["exr"], reference) if reference else \
            {"relative_rmse": float(known["relative_rmse"]), "relative_max":
             float(known["relative_max"]), "rmse": nan} if known else \
            {"relative_rmse": nan, "relative_max": nan, "rmse": nan}
        stages = r["stages"]
        scattering_ms = stages.get("total", 0.0) - stages.get("scene", 0.0)
        row = {"scene": scene, "size": size, "method": method, "config": label,
               "options": " ".join(options), "rectification": "linear" if r["linear"] else
               ("reprojection" if method in ("prefiltered", "minmax") else ""),
               "relative_rmse": c["relative_rmse"], "relative_max": c["relative_max"],
               "shadow_relative_rmse": c["rmse"] / signal if signal > 0 else
               float(known["shadow_relative_rmse"]) if known else nan,
               "scattering_ms": scattering_ms, "total_ms": stages.get("total", 0.0),
               "timer": r["timer"], "texture_bytes": r["memory"], "adaptive_level": r["level"],
               "sample_distance": r["sample_distance"], "composite": r["composite"]}
        for stage in ("scene", "shadow map", "rectification", "adaptive", "prefilter",
                      "min-max mipmap", "composite"):
            row[stage.replace(" ", "_") + "_ms"] = stages.get(stage, 0.0)
        self.rows.append(row)
        self.progress("%s %s %s %-28s %8.1f ms  error %.4f" % (scene, size, method, label,
                                                              scattering_ms, row["relative_rmse"]))
        return row


def prefiltered_sweep(quick):
    """(label, pss-render options) of the prefiltered configurations."""
    # The default is the adaptive quality mode, which picks one of the presets per scene.
    configs = [("default", [])]
    for preset in ("fast", "balanced", "accurate"):
        configs.append(("preset-" + preset, ["--preset", preset]))
    for m in ((8, 64) if quick else (8, 32, 64)):
        configs.append(("M%d" % m, ["--coefficients", str(m)]))
    for n in ((256, 512) if quick else (256, 512, 1024, 2048, 4096)):
        configs.append(("map%d" % n, ["--shadow-map", "%dx%d" % (n, n)]))
    for bits in (8, 32):
        configs.append(("%dbit" % bits, ["--precision", str(bits)]))
    # The flags below change the reconstruction, not the quality: measured at Balanced's
    # settings (--quality fixed), like the quality flags above, which imply it.
    for regions in ((3,) if quick else (2, 3)):
        configs.append(("regions%d" % regions, ["--quality", "fixed", "--regions", str(regions)]))
    configs.append(("ringing-suppression", ["--quality", "fixed", "--ringing-suppression"]))
    configs.append(("paper", ["--quality", "fixed", "--ringing-suppression", "--no-lanczos",
                              "--depth-offset", "0", "--max-pieces", "1", "--epipole-disc", "0"]))
    for mode in ("linear", "reprojection"):
        configs.append(("rect-" + mode, ["--rectification", mode]))
    # Fewer rays: the default evaluated once per N x N block, upsampled with the depth buffer.
    for n in ((2, 3) if quick else (2, 3, 4)):
        configs.append(("default-isd%d" % n, ["--image-sample-distance", str(n)]))
    if not quick:
        configs += [("M32-map512", ["--coefficients", "32", "--shadow-map", "512x512"]),
                    ("M64-map1024-32bit", ["--coefficients", "64", "--shadow-map",
                                           "1024x1024", "--precision", "32"]),
                    ("M8-map256-8bit", ["--coefficients", "8", "--shadow-map", "256x256",
                                        "--precision", "8"])]
    return configs


def raymarch_sweep(quick, positional=False):
    # Fine enough that "the fastest configuration reaching the error" is not a coarse step.
    # A positional light's equi-angular march is within 0.05% of the reference at 512 steps
    # (its cube-face shadows make a step dear): no more there.
    steps = (16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512) if quick or positional else \
        (16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512, 1024, 2048)
    # And some with one ray per N x N pixels (ImageSampleDistance), as every method can: each
    # method is compared at its best, fewer rays included; not for a positional light, whose
    # glow N > 1 loses (docs/accuracy.md, "Fewer rays").
    return [("steps%d" % s, ["--steps", str(s)]) for s in steps] + \
        [("steps%d-isd%d" % (s, n), ["--steps", str(s), "--image-sample-distance", str(n)])
         for s in (64, 256, 384) for n in (2, 3) if not positional]


def minmax_sweep(quick):
    """The min-max march (Chen et al. 2011) over the rectified map: its map is its quality."""
    configs = [("default", [])]
    for n in ((256, 512, 2048) if quick else (256, 512, 2048, 4096)):
        configs.append(("map%d" % n, ["--shadow-map", "%dx%d" % (n, n)]))
    configs.append(("rect-reprojection", ["--rectification", "reprojection"]))
    configs.append(("default-isd2", ["--image-sample-distance", "2"]))
    for n in (2, 3):
        configs.append(("map2048-isd%d" % n, ["--shadow-map", "2048x2048",
                                              "--image-sample-distance", str(n)]))
    return configs


def pareto(rows):
    """Rows not beaten in both time and error."""
    front = []
    for r in sorted(rows, key=lambda r: (r["scattering_ms"], r["relative_rmse"])):
        if not front or r["relative_rmse"] < front[-1]["relative_rmse"]:
            front.append(r)
    return front


def scene_rows(rows, scene, size):
    """The scene's swept configurations at that size, and the prefiltered default's row."""
    mine = [r for r in rows if r["scene"] == scene and r["size"] == size and
            not r["config"].startswith("scaling")]
    return mine, next(r for r in mine if r["method"] == "prefiltered" and r["config"] == "default")


def fastest(rows, target, method=None):
    """The fastest row at most `target`'s error (of `method` when given), or None."""
    hits = [r for r in rows if r["relative_rmse"] <= target and method in (None, r["method"])]
    return min(hits, key=lambda r: r["scattering_ms"]) if hits else None


def headline(rows, scene, size):
    """Fastest prefiltered run at least as accurate as the prefiltered default, and the
    fastest run of each baseline (ray marching; the min-max march) that reaches it too."""
    mine, default = scene_rows(rows, scene, size)
    target = default["relative_rmse"]
    best_pre = fastest(mine, target, "prefiltered")
    out = {"scene": scene, "size": size, "target_error": target,
           "prefiltered": best_pre["config"], "prefiltered_ms": best_pre["scattering_ms"]}
    for method in ("raymarch", "minmax"):
        best = fastest(mine, target, method)
        out[method] = best["config"] if best else None
        out[method + "_ms"] = best["scattering_ms"] if best else None
        out[method + "_ratio"] = best["scattering_ms"] / best_pre["scattering_ms"] if best else None
    return out


def landing(rows, scene, size):
    """Where the default (the adaptive mode) lands against every other configuration of
    every method: on the Pareto front when none is both at most its error and more than 1.1x
    faster (the margin is the machines' noise); the fastest configuration at or below its
    error is its nearest competitor either way. The default with an ImageSampleDistance it
    already uses is the default itself, not a rival."""
    mine, default = scene_rows(rows, scene, size)
    same = {"default-isd%d" % n for n in range(1, default["sample_distance"] + 1)}
    best = fastest([r for r in mine if r is not default and not
                    (r["method"] == "prefiltered" and r["config"] in same)],
                   default["relative_rmse"])
    return {"scene": scene, "size": size, "level": default["adaptive_level"],
            "sample_distance": default["sample_distance"],
            "error": default["relative_rmse"], "ms": default["scattering_ms"],
            "on_front": not best or best["scattering_ms"] * 1.1 >= default["scattering_ms"],
            "nearest": "%s %s (%.4f at %.1f ms, %.2fx the default's time)" % (
                best["method"], best["config"], best["relative_rmse"], best["scattering_ms"],
                best["scattering_ms"] / default["scattering_ms"]) if best else "none"}


SOFTWARE_RENDERER = re.compile("llvmpipe|softpipe|swrast")


def environment():
    info = {"python": platform.python_version(), "machine": platform.machine()}
    try:
        out = subprocess.run(["glxinfo", "-B"], capture_output=True, text=True).stdout
        for key in ("OpenGL renderer string", "OpenGL core profile version string", "Device"):
            m = re.search(key + r": (.*)", out)
            if m:
                info[key] = m.group(1).strip()
    except OSError:
        pass
    try:
        cpu = open("/proc/cpuinfo").read()
        info["cpu"] = re.search(r"model name\s*: (.*)", cpu).group(1)
        info["cores"] = str(cpu.count("processor\t:"))
    except (OSError, AttributeError):
        pass
    try:
        # Under EGL there is no glxinfo: NVIDIA's tool names the GPU and its driver.
        out = subprocess.run(["nvidia-smi", "--query-gpu=name,driver_version",
                              "--format=csv,noheader"], capture_output=True, text=True)
        if out.returncode == 0 and out.stdout.strip():
            info["nvidia-smi"] = out.stdout.strip().splitlines()[0]
    except OSError:
        pass
    renderer = info.get("OpenGL renderer string", "")
    info["device"] = "CPU (software rasterizer)" if SOFTWARE_RENDERER.search(renderer) else \
        "GPU" if renderer or "nvidia-smi" in info else "unknown (no glxinfo)"
    return info


def main():
    args = parse_args()
    quick = args.quick
    bench = Bench(args)
    scenes = ("spheres", "forest") if quick else \
        ("spheres", "scaffold", "colonnade", "forest", "spot", "point", "scaffold-fog", "scaffold-smoke")
    if args.scenes:
        scenes = tuple(args.scenes.split(","))
        unknown = [s for s in scenes if s.split(":")[0] not in SCENES]
        if unknown:
            sys.exit("pss_bench.py: --scenes: unknown %s; the scenes are %s" %
                     (", ".join(unknown), " ".join(SCENES)))
    sizes = ("960x540",) if quick else ("960x540", "1920x1080") + (("3840x2160",) if args.full else ())
    if args.size:
        if not re.fullmatch(r"[1-9][0-9]*x[1-9][0-9]*", args.size):
            sys.exit("pss_bench.py: --size %s: expected WxH, e.g. 1920x1080" % args.size)
        sizes = (args.size,)
    pre, mm = prefiltered_sweep(quick), minmax_sweep(quick)
    ray = {s: raymarch_sweep(quick, s in POSITIONAL) for s in scenes}
    forest_sizes = (250, 1000, 4000) if quick else (250, 1000, 4000, 16000)
    map_sizes = (256, 512, 1024, 2048) if quick else (256, 512, 1024, 2048, 4096)
    screens = ("480x270", "960x540") if quick else ("480x270", "960x540", "1920x1080")
    if args.no_scaling:
        forest_sizes, map_sizes, screens = (), (), ()
    bench.total = len(sizes) * sum(len(pre) + len(ray[s]) + (0 if s in NO_MINMAX else len(mm))
                                   for s in scenes) + \
        3 * len(forest_sizes) + len(map_sizes) + 3 * len(screens)
    complexity = {}
    convergence, signals = {}, {}

    def reference(scene, size):
        """Ray marching well past convergence, checked by doubling steps and map."""
        key = (scene, size)
        if args.errors_from:
            return None, 0.0  # the errors are read, not measured
        if key not in signals:
            # Past every swept configuration (ray marching up to 1024 / 2048 steps, 2048^2 map).
            steps, n = (2048, 4096) if quick else (4096, 4096)
            base = "%s-%s-reference" % (scene.replace(":", ""), size)
            ref = bench.render(scene, size, "raymarch", ["--steps", str(steps), "--shadow-map",
                               "%dx%d" % (n, n)], base, frames=0)["exr"]
            fine = bench.render(scene, size, "raymarch", ["--steps", str(2 * steps), "--shadow-map",
                                "%dx%d" % (min(2 * n, 8192), min(2 * n, 8192))], base + "-doubled",
                                frames=0)["exr"]
            unshadowed = bench.render(scene, size, "raymarch", ["--no-shadows"], base + "-unshadowed",
                                      frames=0)["exr"]
            convergence[key] = {"steps": steps, "map": n,
                                "doubled_change": bench.compare(ref, fine)["relative_rmse"]}
            signals[key] = (ref, bench.compare(unshadowed, ref)["rmse"])
            bench.progress("reference %s %s: %d steps, %d^2; doubling both changes it by %.5f"
                           % (scene, size, steps, n, convergence[key]["doubled_change"]))
        return signals[key]

    for scene in scenes:
        for size in sizes:
            ref, signal = reference(scene, size)
            for label, options in pre:
                bench.measure(scene, size, "prefiltered", options, label, ref, signal)
            for label, options in ray[scene]:
                bench.measure(scene, size, "raymarch", options, label, ref, signal)
            if scene in NO_MINMAX:
                continue
            for label, options in mm:
                bench.measure(scene, size, "minmax", options, label, ref, signal)
            # The scene's complexity as the min-max march sees it: hierarchy steps per pixel.
            r = bench.render(scene, size, "minmax", ["--hierarchy-steps"], "%s-%s-minmax-steps" %
                             (scene.replace(":", ""), size), frames=0)
            complexity[(scene, size)] = r["steps"]
            bench.progress("%s %s: %.1f min-max hierarchy steps per pixel" % (scene, size, r["steps"]))

    # Scaling: screen pixels, shadow-map size, depth complexity.
    scaling = {"screen": [], "map": [], "forest": []}
    for screen in screens:
        for method, options in (("prefiltered", []), ("raymarch", ["--steps", "256"]),
                                ("minmax", [])):
            r = bench.measure("spheres", screen, method, options, "scaling")
            scaling["screen"].append((screen, method, r["scattering_ms"]))
    for n in map_sizes:
        r = bench.measure("spheres", "960x540", "prefiltered", ["--shadow-map", "%dx%d" % (n, n)],
                          "scaling-map%d" % n)
        scaling["map"].append((n, r["prefilter_ms"], r["scattering_ms"]))
    for trees in forest_sizes:
        for method, options in (("prefiltered", []), ("raymarch", ["--steps", "256"]),
                                ("minmax", [])):
            r = bench.measure("forest:%d" % trees, "960x540", method, options, "scaling")
            scaling["forest"].append((trees, method, r["scattering_ms"], r["composite_ms"]))
        r = bench.render("forest:%d" % trees, "960x540", "minmax", ["--hierarchy-steps"],
                         "forest%d-960x540-minmax-steps" % trees, frames=0)
        complexity[("forest:%d" % trees, "960x540")] = r["steps"]

    write_outputs(args.out, bench, scenes, sizes, convergence, scaling, quick, complexity)


def write_outputs(out, bench, scenes, sizes, convergence, scaling, quick, complexity):
    rows = bench.rows
    with open(os.path.join(out, "results.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    # A scene and size without errors (--errors-from a file without them) has times only.
    pairs = [(s, z) for s in scenes for z in sizes
             if not math.isnan(scene_rows(rows, s, z)[1]["relative_rmse"])]
    heads = [headline(rows, s, z) for s, z in pairs]
    lands = [landing(rows, s, z) for s, z in pairs]
    env = environment()
    plots = make_plots(out, rows, scenes, sizes, scaling)

    lines = ["# Benchmark: the speed/accuracy trade", "",
             "`./pss bench%s`, %s. Every number below is measured in this run." %
             (" --quick" if quick else "", time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())), "",
             "## Machine", ""]
    for k, v in env.items():
        lines.append("- %s: %s" % (k, v))
    if bench.opengl:
        lines.append("- OpenGL as pss-render saw it (vendor; renderer; version): %s" % bench.opengl)
    if bench.args.errors_from:
        lines.append("- errors: read from %s (the same configurations measured on another "
                     "machine; no references rendered here)" % os.path.basename(bench.args.errors_from))
    lines += ["- stage timing: %s for every configuration (medians of %d frames after a warm-up "
              "frame; on a software rasterizer the GL timer queries miss compute work, so each "
              "stage is bracketed by glFinish and timed by the wall clock there)" %
              (bench.clock, bench.frames), "",
              "Absolute times on a software rasterizer mean little; ratios measured side by side "
              "mean a lot.", "", "## References", "",
              "| scene | size | steps | map | change when both are doubled |", "|---|---|---|---|---|"]
    for (scene, size), c in sorted(convergence.items()):
        lines.append("| %s | %s | %d | %d² | %.4f%% |" % (scene, size, c["steps"], c["map"],
                                                        100 * c["doubled_change"]))
    lines += ["", "## Headline", "",
              "Per scene: the fastest prefiltered configuration, the fastest ray-marched one and "
              "the fastest min-max march that reach the error of the prefiltered default (the "
              "adaptive quality mode), scattering time (frame minus scene rendering); min-max "
              "steps per pixel: the scene's complexity as the min-max march sees it.", "",
              "| scene | size | error | min-max steps/pixel | prefiltered | ms | ray marched | ms | ratio "
              "| min-max | ms | ratio |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for h in heads:
        cells = []
        for method in ("raymarch", "minmax"):
            cells += [h[method] or "not reached",
                      "%.1f" % h[method + "_ms"] if h[method + "_ms"] else "-",
                      "%.2fx" % h[method + "_ratio"] if h[method + "_ratio"] else "-"]
        lines.append("| %s | %s | %.4f | %.1f | %s | %.1f | %s |" % (
            h["scene"], h["size"], h["target_error"], complexity.get((h["scene"], h["size"]), float("nan")),
            h["prefiltered"], h["prefiltered_ms"], " | ".join(cells)))
    lines += ["", "## Where the adaptive default lands", "",
              "The default (the adaptive quality mode) picks a preset per scene from the shadow "
              "edges per rectified row and the light's angle (docs/performance.md, \"Quality "
              "that follows the scene\"). On the front: no configuration of any method is both "
              "at most the default's error and more than 1.1x faster. The fastest at or below "
              "the default's error is named either way.", "",
              "| scene | size | level chosen, ImageSampleDistance | rel. RMSE | scattering ms | on the Pareto front "
              "| fastest at or below its error |",
              "|---|---|---|---|---|---|---|"]
    for l in lands:
        lines.append("| %s | %s | %s | %.4f | %.1f | %s | %s |" % (
            l["scene"], l["size"], "%s, N %d" % (l["level"], l["sample_distance"]), l["error"],
            l["ms"], "yes" if l["on_front"] else "no", l["nearest"]))
    lines += ["", "The ratios are the baseline's time over the prefiltered method's. The paper "
              "reports about 20x against min-max ray marching on a complex scene, 1.8x on a simple "
              "one, and 2.24 ms at 1920x1080 with a 1024² map and M 16 on a 2013 GPU (Fig. 7).", "",
              "## All configurations", "",
              "| scene | size | method | config | rectification | rel. RMSE | rel. max | / shadow signal "
              "| scattering ms | shadow map | rectification | prefilter or min-max mipmap | composite | texture MB |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append("| %s | %s | %s | %s | %s | %.4f | %.3f | %.3f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |"
                     % (r["scene"], r["size"], r["method"], r["config"], r["rectification"],
                        r["relative_rmse"], r["relative_max"], r["shadow_relative_rmse"],
                        r["scattering_ms"], r["shadow_map_ms"], r["rectification_ms"],
                        r["prefilter_ms"] + r["min-max_mipmap_ms"], r["composite_ms"],
                        r["texture_bytes"] / 1e6))
    lines += ["", "## Scaling", ""]
    for plot in plots:
        lines.append("![%s](%s)" % (plot, plot))
    lines += ["", "Screen size (spheres, scattering ms): " + ", ".join(
        "%s %s %.1f" % s for s in scaling["screen"]),
        "", "Map size (spheres 960x540, prefilter ms): " + ", ".join(
        "%d² %.1f" % (n, p) for n, p, _ in scaling["map"]),
        "", "Depth complexity (forest:N, 960x540, scattering ms / composite or march ms): " +
        ", ".join("%d trees %s %.1f / %.1f" % f for f in scaling["forest"]),
        "", "Min-max hierarchy steps per pixel: " + ", ".join(
            "%s %s %.1f" % (k[0], k[1], v) for k, v in sorted(complexity.items())), ""]
    with open(os.path.join(out, "report.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines[lines.index("## Headline"):lines.index("## All configurations")]))
    summary = {"rows": len(rows), "headline": heads, "adaptive": lands,
               "hierarchy_steps": {"%s %s" % k: v for k, v in complexity.items()},
               "device": env.get("device"),
               "renderer": env.get("OpenGL renderer string") or bench.opengl or None}
    print("PSS_BENCH_SUMMARY " + json.dumps(summary))


def make_plots(out, rows, scenes, sizes, scaling):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is missing: no plots", file=sys.stderr)
        return []
    names = []
    for scene in scenes:
        for size in sizes:
            if math.isnan(scene_rows(rows, scene, size)[1]["relative_rmse"]):
                continue  # times without errors: no error-against-time plot
            fig, ax = plt.subplots(figsize=(8, 4))
            for method, marker in (("prefiltered", "o"), ("raymarch", "s"), ("minmax", "^")):
                mine = [r for r in rows if r["scene"] == scene and r["size"] == size and
                        r["method"] == method and not r["config"].startswith("scaling")]
                ax.scatter([r["scattering_ms"] for r in mine], [r["relative_rmse"] for r in mine],
                           marker=marker, label=method)
                front = pareto(mine)
                ax.plot([r["scattering_ms"] for r in front], [r["relative_rmse"] for r in front])
                for r in mine:
                    ax.annotate(r["config"], (r["scattering_ms"], r["relative_rmse"]), fontsize=6)
                default = [r for r in mine if r["config"] == "default"]
                if default and method == "prefiltered":
                    ax.scatter([default[0]["scattering_ms"]], [default[0]["relative_rmse"]],
                               marker="*", s=160, color="red", zorder=5,
                               label="default: adaptive (%s%s)" % (default[0]["adaptive_level"],
                                   "" if default[0]["composite"] == method else
                                   ", timed: the " + default[0]["composite"]))
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("scattering time per frame (ms)")
            ax.set_ylabel("relative RMSE against the reference")
            ax.set_title("%s %s: error against time" % (scene, size))
            # Outside the axes: the front and the default sit where a legend inside would go.
            ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7)
            name = "pareto-%s-%s.png" % (scene.replace(":", ""), size)
            fig.tight_layout()
            fig.savefig(os.path.join(out, name), dpi=110)
            plt.close(fig)
            names.append(name)
    if not scaling["screen"]:
        return names
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for method in ("prefiltered", "raymarch", "minmax"):
        pts = [(int(s.split("x")[0]) * int(s.split("x")[1]), ms) for s, m, ms in scaling["screen"]
               if m == method]
        axes[0].plot([p for p, _ in pts], [ms / p * 1e6 for p, ms in pts], "o-", label=method)
        # The per-pixel stage: the composite (prefiltered) or the march (ray marched).
        pts = [(t, ms) for t, m, _, ms in scaling["forest"] if m == method]
        axes[2].plot([t for t, _ in pts], [ms for _, ms in pts], "o-", label=method)
    axes[0].set_xlabel("screen pixels")
    axes[0].set_ylabel("ns per pixel")
    axes[0].set_title("time per pixel against screen size")
    axes[1].plot([n * n for n, _, _ in scaling["map"]], [p for _, p, _ in scaling["map"]], "o-")
    axes[1].set_xlabel("shadow-map texels")
    axes[1].set_ylabel("prefilter ms")
    axes[1].set_title("prefilter against map size")
    axes[2].set_xlabel("trees (forest:N)")
    axes[2].set_ylabel("composite / march ms")
    axes[2].set_title("per-pixel time against depth complexity")
    for ax in axes:
        ax.set_xscale("log")
    axes[0].legend()
    axes[2].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scaling.png"), dpi=110)
    plt.close(fig)
    names.append("scaling.png")
    return names


if __name__ == "__main__":
    main()
