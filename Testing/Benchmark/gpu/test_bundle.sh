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
# Every library from the bundle or the system's folders, none from a build or the VTK cache.
strays=$(LD_LIBRARY_PATH="$temp/pss-gpu-bench/lib" ldd "$temp/pss-gpu-bench/bin/pss-render" |
  awk '/=>/ {print $3}' | grep -v -e "^$temp/pss-gpu-bench/lib/" -e '^/lib/' -e '^/usr/lib/' || true)
[ -z "$strays" ] || { echo "libraries from outside the bundle: $strays"; exit 1; }
# Only the unpacked folder: no LD_LIBRARY_PATH or PATH from the configuration.
env -u LD_LIBRARY_PATH -u DISPLAY PATH=/usr/bin:/bin sh "$temp/pss-gpu-bench/run.sh" --smoke "$temp/out"
rows=$(tail -n +2 "$temp/out/results.csv" | wc -l)
timed=$(tail -n +2 "$temp/out/results.csv" | awk -F, '$10 > 0' | wc -l)
echo "bundle $(stat -c %s "$archive") bytes; $rows rows, $timed timed"
[ "$rows" -ge 40 ] && [ "$timed" -eq "$rows" ] && [ -f "$temp/out/spheres-320x180-prefiltered-default.png" ]
