#!/bin/sh
# The GPU benchmark, run from the unpacked bundle of ./pss gpu-bundle on a machine with a GPU
# and no network: the forest and the spheres at 1920x1080, the prefiltered default and its
# presets and sweeps, min-max and ray marching over their sweeps (pss_bench.py --quick), per-stage
# times from the GL timer queries, each configuration's error from errors-1920x1080.csv (this
# project's llvmpipe run of the same configurations: the error does not depend on the device).
#
#   run.sh [OUT]           the benchmark; into OUT (default ./out) 8 files: results.csv,
#                          report.md, the 2 plots, gpu.txt and three images to check against a
#                          CPU run (the rest of the run stays in a temporary folder)
#   run.sh --smoke [OUT]   the spheres at 320x180 alone, one frame each (the bundle's own test)
#
# Needs python3 with numpy and matplotlib (the plots; without it, no plots) and the GPU driver's
# EGL (glvnd's libEGL and libOpenGL travel in lib/).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
smoke=0
if [ "${1:-}" = --smoke ]; then
  smoke=1
  shift
fi
out=${1:-$PWD/out}
mkdir -p "$out"
work=$(mktemp -d "${TMPDIR:-/tmp}/pss-gpu-bench.XXXXXX")
export LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
# NVIDIA's driver where a container mounts it; glvnd otherwise finds the vendors it knows.
for d in /usr/local/nvidia/lib64 /usr/local/nvidia/lib; do
  [ -d "$d" ] && LD_LIBRARY_PATH="$LD_LIBRARY_PATH:$d"
done
vendor=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
if [ -z "${__EGL_VENDOR_LIBRARY_FILENAMES:-}" ] && [ -f "$vendor" ]; then
  export __EGL_VENDOR_LIBRARY_FILENAMES="$vendor"
fi
unset DISPLAY
{ nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader 2>/dev/null ||
    echo "no nvidia-smi"; uname -a; } > "$out/gpu.txt"
# One frame first: a device the window cannot take is refused here with pss-render's message.
"$here/bin/pss-render" --scene spheres --size 64x36 --output "$out/check.png" >> "$out/gpu.txt"
rm -f "$out/check.png"
started=$(date +%s)
if [ "$smoke" = 1 ]; then
  python3 "$here/bench/pss_bench.py" --bin "$here/bin" --out "$work" --quick --size 320x180 \
    --scenes spheres --frames 1 --no-scaling --errors-from "$here/bench/errors-1920x1080.csv"
else
  python3 "$here/bench/pss_bench.py" --bin "$here/bin" --out "$work" --quick --size 1920x1080 \
    --scenes forest,spheres --frames 5 --no-scaling --errors-from "$here/bench/errors-1920x1080.csv"
fi
echo "bench: $(( $(date +%s) - started )) s" >> "$out/gpu.txt"
# What comes back: the table, the report, the plots and three images beside gpu.txt.
cp "$work/results.csv" "$work/report.md" "$out/"
for f in "$work"/pareto-*.png "$work"/images/*-prefiltered-default.png \
  "$work"/images/forest-*-minmax-default.png; do
  [ -f "$f" ] && cp "$f" "$out/"
done
echo "$out"
