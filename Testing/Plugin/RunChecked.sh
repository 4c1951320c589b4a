#!/bin/bash
# Runs a command and passes only if it exits 0 and prints the expected text: ctest's
# PASS_REGULAR_EXPRESSION alone ignores the exit code, and a ParaView process that crashes
# on exit after printing its verdict must fail.
#   RunChecked.sh EXPECTED COMMAND...
expected=$1
shift
log=$(mktemp)
trap 'rm -f "$log"' EXIT
"$@" 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
if [ "$rc" != 0 ]; then
  echo "FAILED: exit code $rc: $*"
  exit 1
fi
if ! grep -q -- "$expected" "$log"; then
  echo "FAILED: the output lacks '$expected'"
  exit 1
fi
