#!/bin/bash
# Client-server: pvserver on localhost, the plugin loaded on both sides (LoadPlugin remote and
# local), the same image as the built-in session's baseline.
#   RunClientServer.sh PVSERVER PVPYTHON PORT  TestPluginView.py args...
set -u
pvserver=$1 pvpython=$2 port=$3
shift 3
log=$(mktemp)
"$pvserver" --server-port="$port" --force-offscreen-rendering > "$log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null; wait $server 2>/dev/null; rm -f "$log"' EXIT
for _ in $(seq 1 100); do
  grep -q "Accepting connection" "$log" && break
  sleep 0.2
done
grep -q "Accepting connection" "$log" || { echo "pvserver did not start:"; cat "$log"; exit 1; }
"$pvpython" "$@" --url "cs://localhost:$port"
