#!/usr/bin/env bash
# The two ways a run takes a cruise it did not compute, under mpirun (issue 18): a rank holds the
# flow arrays of its own blocks only (flow/flow_block.hpp, BlockStorage), so each reads its own
# blocks out of a file that holds all of them.
#   1. aerodynamics.initial_solution: the cruise.flow of an earlier run, read at 3 ranks, gives
#      the history of the same run as one process, byte for byte;
#   2. the cruise's checkpoint (step 0, the steady state): written at 2 ranks and resumed at 3
#      with the steps, it gives the history of the serial run that went through;
#   3. the checkpoint of a cruise stopped part-way (SIGUSR1 to mpirun at 2 ranks) resumed at 3:
#      the serial run's convergence history, cruise.flow and history, byte for byte.
#
#   cruise_paths.sh GUSTWB WORKFLOW WORKDIR [--set KEY=VALUE ...]
set -u
gustwb=$1 workflow=$2 work=$3
shift 3
extra=("$@")
rm -rf "$work" && mkdir -p "$work"
source "$(dirname "$0")/open_mpi_env.sh"
source "$(dirname "$0")/../support/signal_in_cruise.sh"

# run NAME NP ARGS...: gustwb run of the workflow into $work/NAME, as one process (NP 1) or under
# mpirun.
run() {
  local name=$1 np=$2
  shift 2
  local launcher=()
  [ "$np" -gt 1 ] && launcher=(timeout 600 mpirun --oversubscribe -np "$np")
  "${launcher[@]}" "$gustwb" run "$workflow" --output "$work/$name" --force "${extra[@]}" "$@" \
    > "$work/$name.log" 2>&1 || { echo "the run '$name' at $np failed"; cat "$work/$name.log"; exit 1; }
}

run serial 1
[ -s "$work/serial/cruise.flow" ] || { echo "the serial run wrote no cruise.flow"; exit 1; }
cruise=$work/serial/cruise.flow
run serial_from_file 1 --set "aerodynamics.initial_solution=$cruise"
run ranks_from_file 3 --set "aerodynamics.initial_solution=$cruise"
grep -q "ranks: 3 (" "$work/ranks_from_file.log" ||
  { echo "the run at 3 ranks did not spread its blocks"; cat "$work/ranks_from_file.log"; exit 1; }
grep -q "cruise from $cruise" "$work/ranks_from_file.log" ||
  { echo "the run at 3 ranks did not take the cruise from the file"; cat "$work/ranks_from_file.log"; exit 1; }
for f in history.csv cruise.flow; do
  cmp "$work/serial_from_file/$f" "$work/ranks_from_file/$f" ||
    { echo "$f of the run from the cruise's file differs between 1 and 3 ranks"; exit 1; }
done

steps=$(sed -n 's/^  steps: \([0-9]*\).*/\1/p' "$work/serial/workflow.resolved.yaml" | head -1)
run cruise_only 2 --set time.steps=0
[ -s "$work/cruise_only/checkpoints/step_0000000000.ckpt" ] ||
  { echo "the run of no steps wrote no cruise checkpoint"; ls -R "$work/cruise_only"; exit 1; }
timeout 600 mpirun --oversubscribe -np 3 "$gustwb" run "$workflow" --resume "$work/cruise_only" \
  "${extra[@]}" --set "time.steps=$steps" > "$work/resumed.log" 2>&1 ||
  { echo "resuming the cruise's checkpoint at 3 ranks failed"; cat "$work/resumed.log"; exit 1; }
grep -q "resuming from checkpoint step 0 " "$work/resumed.log" ||
  { echo "did not resume from the cruise's checkpoint"; cat "$work/resumed.log"; exit 1; }
cmp "$work/serial/history.csv" "$work/cruise_only/history.csv" ||
  { echo "the cruise's checkpoint written at 2 ranks and resumed at 3 differs from the serial run"; exit 1; }
# mpirun itself is signalled (not a `timeout` in front of it, which a SIGUSR1 would end, leaving
# mpirun running on).
mpirun --oversubscribe -np 2 "$gustwb" run "$workflow" --output "$work/stopped" --force \
  "${extra[@]}" > "$work/stopped.log" 2>&1 &
signal_in_cruise $! "$work/stopped" 40 USR1
[ "$status" -eq 3 ] && grep -q "stopped by a signal in the steady cruise after iteration" "$work/stopped.log" ||
  { echo "the cruise stopped at 2 ranks: exit $status, or no stop in the cruise"; cat "$work/stopped.log"; exit 1; }
done_rows=$(($(wc -l < "$work/stopped/convergence.csv") - 1))
timeout 600 mpirun --oversubscribe -np 3 "$gustwb" run "$workflow" --resume "$work/stopped" \
  "${extra[@]}" > "$work/stopped_resumed.log" 2>&1 ||
  { echo "resuming the unfinished cruise at 3 ranks failed"; cat "$work/stopped_resumed.log"; exit 1; }
grep -q "resuming from the checkpoint of the unfinished cruise" "$work/stopped_resumed.log" ||
  { echo "did not resume the unfinished cruise"; cat "$work/stopped_resumed.log"; exit 1; }
for f in convergence.csv cruise.flow history.csv; do
  cmp "$work/serial/$f" "$work/stopped/$f" ||
    { echo "$f of the cruise stopped at 2 ranks and resumed at 3 differs from the serial run's"; exit 1; }
done
echo "a cruise from its file at 3 ranks, from its checkpoint at 2 resumed at 3 ($steps steps), and stopped at 2 after iteration $done_rows and resumed at 3, give the serial histories"
