"""pss-render over the benchmark's configurations, for the sanitized configurations.

Every method, preset, rectification and ray budget (ImageSampleDistance 1 to 4) on the four
bench scenes at a small size, then spot and point lights, two lights, the epipole on screen,
a parallel camera and a volume with graded and threshold shadows, each with the three methods,
and the ray march the benchmark once saw end in a heap corruption (the scaffold, 256 steps,
N 2) at the bench's 1920x1080. Run under AddressSanitizer and UndefinedBehaviorSanitizer, any
report ends its run with a non-zero exit code and the report on stderr: the sweep fails and
prints it. Prints the counts.

    sweep_render.py PSS_RENDER WORKDIR [--size WxH]
"""
import argparse
import os
import subprocess
import sys
import time

BENCH_SCENES = ["spheres", "scaffold", "colonnade", "forest"]


def cases():
    """(name, flags) of every run."""
    out = []
    for scene in BENCH_SCENES:
        s = ["--scene", scene]
        out.append((scene + " adaptive", s))
        for preset in ("fast", "balanced", "accurate"):
            out.append(("%s %s" % (scene, preset), s + ["--preset", preset]))
        for rect in ("linear", "reprojection"):
            out.append(("%s %s" % (scene, rect), s + ["--rectification", rect]))
        for n in (1, 2, 3, 4):
            out.append(("%s adaptive N %d" % (scene, n), s + ["--image-sample-distance", str(n)]))
            out.append(("%s minmax N %d" % (scene, n), s + ["--method", "minmax", "--image-sample-distance", str(n)]))
        out.append(("%s minmax hierarchy steps" % scene,
                    s + ["--method", "minmax", "--hierarchy-steps", "--scattering-only", "--output-ext", ".exr"]))
        for steps in (64, 256):
            for n in (1, 2):
                out.append(("%s raymarch %d N %d" % (scene, steps, n),
                            s + ["--method", "raymarch", "--steps", str(steps), "--image-sample-distance", str(n)]))
        out.append(("%s no timed choice" % scene, s + ["--quality", "adaptive", "--no-timed-choice"]))
    spheres = ["--scene", "spheres"]
    extra = {
        "spot": spheres + ["--light-type", "spot", "--light-position", "0.5,4.5,0.5", "--light-cone-angle", "25"],
        "point": spheres + ["--light-type", "point", "--light-position", "0.5,4.5,0.5", "--light-attenuation", "0,0,1"],
        "two lights": spheres + ["--add-light", "spot position=2.5,3.5,6 focal-point=0,0,0 cone-angle=30 intensity=5"],
        "epipole on screen": spheres + ["--light-direction", "0.05,-0.263,-0.965"],
        "parallel camera": spheres + ["--parallel-projection"],
        "volume graded": ["--scene", "plume", "--volume", "--volume-shadows", "graded"],
        "volume threshold": ["--scene", "plume", "--volume", "--volume-shadows", "threshold"],
        "height fog": ["--scene", "scaffold", "--height-fog", "1"],
        "height fog spot": spheres + ["--light-type", "spot", "--light-position", "0.5,4.5,0.5",
                                      "--light-cone-angle", "25", "--height-fog", "0.5,0.2"],
        "density volume": ["--scene", "scaffold", "--medium", "smoke:16"],
        "density volume upsampled": ["--scene", "scaffold", "--medium", "smoke:16", "--image-sample-distance", "2"],
        "density volume graded": ["--scene", "plume", "--volume", "--medium", "plume", "--medium-scale", "2"],
    }
    for name, flags in extra.items():
        for method in ("prefiltered", "minmax", "raymarch"):
            out.append(("%s %s" % (name, method), flags + ["--method", method]))
    return out


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("render")
    parser.add_argument("workdir")
    parser.add_argument("--size", default="160x90")
    opts = parser.parse_args()
    os.makedirs(opts.workdir, exist_ok=True)
    runs = [(name, flags + ["--size", opts.size]) for name, flags in cases()]
    runs.append(("scaffold raymarch 256 N 2 at 1920x1080",
                 ["--scene", "scaffold", "--method", "raymarch", "--steps", "256", "--image-sample-distance", "2",
                  "--size", "1920x1080", "--timing", "--frames", "3"]))
    failures = []
    started = time.time()
    for i, (name, flags) in enumerate(runs):
        ext = ".png"
        if "--output-ext" in flags:
            at = flags.index("--output-ext")
            ext = flags[at + 1]
            flags = flags[:at] + flags[at + 2:]
        args = [opts.render] + flags + ["--output", os.path.join(opts.workdir, "sweep%s" % ext)]
        run = subprocess.run(args, capture_output=True, text=True, errors="replace")
        report = "Sanitizer" in run.stderr or "runtime error" in run.stderr
        if run.returncode != 0 or report:
            failures.append("%s (exit %d): %s\n%s" % (name, run.returncode, " ".join(args), run.stderr[-6000:]))
        print("[%d/%d] %s: %s" % (i + 1, len(runs), name, "FAILED" if failures and failures[-1].startswith(name) else "ok"),
              flush=True)
    print("sanitized sweep: %d runs of pss-render in %.0f s, %d failed or reported"
          % (len(runs), time.time() - started, len(failures)))
    for f in failures:
        print(f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
