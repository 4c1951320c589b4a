#!/bin/sh
# The GPU bundle's own test, here on llvmpipe through the same EGL path: ./pss gpu-bundle, the
# archive unpacked in TEMP, its run.sh --smoke with DISPLAY unset; the table must hold a
# timed row for each configuration of the quick sweep on the spheres, and nothing the bundle
# needs may come from the build tree.
#   test_bundle.sh ROOT TEMP
set -eu
root=$1
temp=$2/gpu-bundle-test
rm -rf "$temp"
mkdir -p "$temp"
archive=$("$root/pss" gpu-bundle "$temp/pss-gpu-bench.tar.xz")
tar -C "$temp" -xJf "$archive"
# Only the unpacked folder: no LD_LIBRARY_PATH or PATH from the configuration.
env -u LD_LIBRARY_PATH -u DISPLAY PATH=/usr/bin:/bin sh "$temp/pss-gpu-bench/run.sh" --smoke "$temp/out"
rows=$(tail -n +2 "$temp/out/results.csv" | wc -l)
timed=$(tail -n +2 "$temp/out/results.csv" | awk -F, '$10 > 0' | wc -l)
echo "bundle $(stat -c %s "$archive") bytes; $rows rows, $timed timed"
[ "$rows" -ge 40 ] && [ "$timed" -eq "$rows" ] && [ -f "$temp/out/spheres-320x180-prefiltered-default.png" ]
