#!/bin/bash
# Client-server: pvserver on localhost, the plugin loaded on both sides (LoadPlugin remote and
# local), the same image as the built-in session's baseline.
#   RunClientServer.sh PVSERVER PVPYTHON PORT  TestPluginView.py args...
set -u
pvserver=$1 pvpython=$2 port=$3
shift 3
. "$(dirname "$0")/StartServer.sh"
start_pvserver "$(mktemp)" "$pvserver" --server-port="$port" --force-offscreen-rendering
rc=0
"$pvpython" "$@" --url "cs://localhost:$port" || rc=$?
finish_pvserver || rc=1
exit $rc
