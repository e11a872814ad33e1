# Sourced by the scripts that stop a run in its steady cruise (tests/restart/stop_and_resume.sh,
# tests/parallel/cruise_paths.sh).
#
# signal_in_cruise PID RUN_DIR ROWS SIGNAL: waits until RUN_DIR/convergence.csv has ROWS lines
# (the cruise part-way: a line an iteration), sends SIGNAL to PID and waits for it to end; its
# exit status is left in $status.
signal_in_cruise() {
  local pid=$1 dir=$2 rows=$3 signal=$4
  for _ in $(seq 1 6000); do
    [ -f "$dir/convergence.csv" ] && [ "$(wc -l < "$dir/convergence.csv")" -ge "$rows" ] && break
    sleep 0.01
  done
  kill -"$signal" "$pid"
  wait "$pid"
  status=$?
}
