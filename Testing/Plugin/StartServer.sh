# Sourced by RunClientServer.sh and RunParallel.sh: start_pvserver LOG COMMAND... runs a
# pvserver command in the background with its output in LOG, stops it when the script exits,
# and waits (up to 30 s) until it accepts connections; on failure it prints LOG and exits 1.
# finish_pvserver, once the client is done, waits (up to 30 s) for the server to exit and
# fails unless it exited 0 (a server that crashes on exit fails the test).
start_pvserver() {
  server_log=$1
  shift
  "$@" > "$server_log" 2>&1 &
  server=$!
  trap 'kill $server 2>/dev/null || true; wait $server 2>/dev/null || true; rm -f "$server_log"' EXIT
  for _ in $(seq 1 150); do
    grep -q "Accepting connection" "$server_log" && return 0
    sleep 0.2
  done
  echo "pvserver did not start:"
  cat "$server_log"
  exit 1
}

finish_pvserver() {
  for _ in $(seq 1 150); do
    kill -0 "$server" 2>/dev/null || break
    sleep 0.2
  done
  if kill -0 "$server" 2>/dev/null; then
    echo "FAILED: pvserver did not exit after its client left"
    return 1
  fi
  local rc=0
  wait "$server" || rc=$?
  if [ "$rc" != 0 ]; then
    echo "FAILED: pvserver exited with $rc:"
    cat "$server_log"
    return 1
  fi
}
