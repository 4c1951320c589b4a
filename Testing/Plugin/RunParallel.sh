#!/bin/bash
# Renders ParallelScene.py's cases in one of the parallel set-ups and compares
# them with the serial images (TestPluginParallel.py):
#   RunParallel.sh serial|mpi N|client-server N  PVBATCH PVSERVER PVPYTHON PORT PLUGIN DATA OUT
# serial writes OUT/serial-*.png, the reference of the others. Debian's mpiexec (Open MPI) runs
# as root only with --allow-run-as-root, more ranks than cores only with --oversubscribe, and
# passes the environment on only with -x.
set -eu
mode=$1 ranks=$2 pvbatch=$3 pvserver=$4 pvpython=$5 port=$6 plugin=$7 data=$8 out=$9
here=$(cd "$(dirname "$0")" && pwd)
mpi=(mpiexec --allow-run-as-root --oversubscribe -np "$ranks" -x DISPLAY -x PV_PLUGIN_PATH
  -x LD_LIBRARY_PATH -x PYTHONPATH)
scene=("$here/ParallelScene.py" --plugin "$plugin" --data-dir "$data")
mkdir -p "$out"
case $mode in
  serial)
    "$pvbatch" "${scene[@]}" --output-prefix "$out/serial"
    exit 0 ;;
  mpi)
    prefix="$out/mpi$ranks"
    "${mpi[@]}" "$pvbatch" --mpi "${scene[@]}" --output-prefix "$prefix" ;;
  client-server)
    prefix="$out/cs$ranks"
    . "$here/StartServer.sh"
    start_pvserver "$(mktemp)" "${mpi[@]}" "$pvserver" --mpi --server-port="$port" --force-offscreen-rendering
    "$pvpython" "${scene[@]}" --output-prefix "$prefix" --url "cs://localhost:$port"
    finish_pvserver ;;
  *)
    echo "usage: RunParallel.sh serial|mpi N|client-server N ..." >&2
    exit 2 ;;
esac
"$pvpython" "$here/TestPluginParallel.py" --reference "$out/serial" --candidate "$prefix"
