#!/usr/bin/env bash
# exit_status.sh STATUS COMMAND...: runs COMMAND, prints what it printed, and then
# "exited STATUS as expected" only when it exited with STATUS (ctest's PASS_REGULAR_EXPRESSION
# alone ignores the exit status: a test's expression names that line too); exits 1 otherwise.
set -u
expected=$1
shift
"$@" 2>&1
status=$?
if [ "$status" -eq "$expected" ]; then
  echo "exited $status as expected"
  exit 0
fi
echo "exited $status, expected $expected"
exit 1
