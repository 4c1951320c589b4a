# Sourced by RunClientServer.sh and RunParallel.sh: start_pvserver LOG COMMAND... runs a
# pvserver command in the background with its output in LOG, stops it when the script exits,
# and waits (up to 30 s) until it accepts connections; on failure it prints LOG and exits 1.
start_pvserver() {
  local log=$1
  shift
  "$@" > "$log" 2>&1 &
  server=$!
  trap 'kill $server 2>/dev/null; wait $server 2>/dev/null; rm -f "'"$log"'"' EXIT
  for _ in $(seq 1 150); do
    grep -q "Accepting connection" "$log" && return 0
    sleep 0.2
  done
  echo "pvserver did not start:"
  cat "$log"
  exit 1
}
