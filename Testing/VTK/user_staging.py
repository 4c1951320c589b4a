"""A user's file is the user's scene: pss-render's staging (floor, sun, framing camera) applies
only to what the flags leave unsaid.

A torus standing over its own ground, written z up (as geoscience and CAD data are) and turned
y up (its twin), each rendered with the user's camera and light in its own frame: the two
scattering-only images must agree (relative RMS at most 0.5%), where a floor staged along the
wrong axis would wall the z-up scene off from its light (relative error 1). A light from below
the staged floor leaves it out with a note, and --floor none and --up are checked too.

    user_staging.py PSS_RENDER PSS_COMPARE WORKDIR
"""
import math
import os
import re
import subprocess
import sys


def torus_over_ground(turn):
    """Triangles of a torus (axis along y, centre 1.5 above the ground) and a ground square,
    in z-up coordinates, each point passed through turn(x, y, z)."""
    points, triangles = [], []
    n_major, n_minor, big, small = 48, 16, 1.0, 0.3
    for i in range(n_major):
        u = 2 * math.pi * i / n_major
        for j in range(n_minor):
            v = 2 * math.pi * j / n_minor
            r = big + small * math.cos(v)
            points.append(turn(r * math.cos(u), small * math.sin(v), 1.5 + r * math.sin(u)))
    for i in range(n_major):
        for j in range(n_minor):
            a = i * n_minor + j
            b = ((i + 1) % n_major) * n_minor + j
            c = ((i + 1) % n_major) * n_minor + (j + 1) % n_minor
            d = i * n_minor + (j + 1) % n_minor
            triangles += [(a, b, c), (a, c, d)]
    base = len(points)
    for x, y in ((-4, -4), (4, -4), (4, 6), (-4, 6)):
        points.append(turn(x, y, 0.0))
    triangles += [(base, base + 1, base + 2), (base, base + 2, base + 3)]
    return points, triangles


def write_ply(path, points, triangles):
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\n" % len(points))
        f.write("property float x\nproperty float y\nproperty float z\n")
        f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(triangles))
        for p in points:
            f.write("%.6f %.6f %.6f\n" % p)
        for t in triangles:
            f.write("3 %d %d %d\n" % t)


def z_up(x, y, z):
    return (x, y, z)


def y_up(x, y, z):
    """The rotation taking +z to +y (and +y to -z)."""
    return (x, z, -y)


def csv(p):
    return ",".join("%g" % c for c in p)


def render(exe, scene, turn, out, *extra):
    """The user's camera and light, given in the scene's own frame; returns pss-render's stderr."""
    args = [exe, "--scene", scene, "--size", "320x180", "--scattering-only", "--output", out,
            "--camera-position", csv(turn(1.0, -9.0, 3.0)), "--camera-focal-point", csv(turn(0.0, 0.0, 1.0)),
            "--camera-view-up", csv(turn(0.0, 0.0, 1.0)), "--light-direction", csv(turn(0.05, 1.0, -0.25))]
    run = subprocess.run(args + list(extra), capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("pss-render %s failed (%d):\n%s" % (" ".join(args + list(extra)), run.returncode, run.stderr))
    return run.stderr


def compared(compare, a, b):
    """(relative RMSE of a against b, b's RMS)."""
    out = subprocess.run([compare, a, b], capture_output=True, text=True).stdout
    match = re.search(r"reference_rms ([0-9.e+-]+) relative_rmse ([0-9.e+-]+)", out)
    if not match:
        sys.exit("pss-compare %s %s: no relative_rmse in\n%s" % (a, b, out))
    return float(match.group(2)), float(match.group(1))


def relative_rmse(compare, a, b):
    return compared(compare, a, b)[0]


def main():
    exe, compare, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    scenes = {}
    for name, turn in (("zup", z_up), ("yup", y_up)):
        scenes[name] = (os.path.join(work, "staging-%s.ply" % name), turn)
        write_ply(scenes[name][0], *torus_over_ground(turn))
    images = {}
    for name, (ply, turn) in scenes.items():
        for method in ("prefiltered", "raymarch"):
            images[name, method] = os.path.join(work, "staging-%s-%s.exr" % (name, method))
            render(exe, ply, turn, images[name, method], "--method", method)
    failures = []
    for method in ("prefiltered", "raymarch"):
        e, rms = compared(compare, images["zup", method], images["yup", method])
        print("z-up scene against its y-up twin (%s): relative RMSE %.5f (the twin's RMS %.4g)" % (method, e, rms))
        if not rms > 1e-3:
            failures.append("%s: the y-up twin has no in-scattering (RMS %g)" % (method, rms))
        if not e <= 0.005:
            failures.append("%s: the z-up scene differs from its y-up twin by %.4f (at most 0.005)" % (method, e))

    # The z-up scene staged as if y were up: the floor would be a wall between the light and
    # the data; it is left out with a note, and the image is the one --floor none gives.
    ply, turn = scenes["zup"]
    walled = os.path.join(work, "staging-zup-up-y.exr")
    log = render(exe, ply, turn, walled, "--method", "raymarch", "--up", "y")
    if "no staged floor" not in log:
        failures.append("--up y on the z-up scene: no note that the floor was left out:\n" + log)
    bare = os.path.join(work, "staging-zup-floor-none.exr")
    render(exe, ply, turn, bare, "--method", "raymarch", "--floor", "none")
    e = relative_rmse(compare, walled, bare)
    print("the floor left out against --floor none: relative RMSE %.5f" % e)
    if not e <= 1e-6:
        failures.append("the blocked floor left out differs from --floor none by %.4g" % e)
    for bad, flag in ((["--up", "w"], "--up"), (["--floor", "wall"], "--floor"),
                      (["--camera-view-up", "0,0,0"], "--camera-view-up")):
        run = subprocess.run([exe, "--scene", ply, "--size", "32x18", "--output",
                              os.path.join(work, "staging-bad.png")] + bad, capture_output=True, text=True)
        if run.returncode == 0 or flag not in run.stderr:
            failures.append("pss-render %s: exit %d, %s" % (" ".join(bad), run.returncode, run.stderr))
    run = subprocess.run([exe, "--scene", "spheres", "--up", "z", "--size", "32x18", "--output",
                          os.path.join(work, "staging-bad.png")], capture_output=True, text=True)
    if run.returncode == 0 or "--up" not in run.stderr:
        failures.append("--up with a built-in scene was not refused: " + run.stderr)
    if failures:
        sys.exit("\n".join(failures))
    print("user staging: 9 checks passed")


if __name__ == "__main__":
    main()
