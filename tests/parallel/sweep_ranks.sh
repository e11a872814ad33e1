#!/usr/bin/env bash
# A sweep under mpirun (issue 18: every workflow runs unchanged): the quasi-steady search, its
# golden-section refinement and the flow solver's confirmation (the C-grid in 4 blocks) at 2 ranks
# give the serial sweep's tables and every case's history, byte for byte; a sweep stopped by
# SIGTERM in a confirmation case at 2 ranks and resumed at 3 gives them too.
#
#   sweep_ranks.sh GUSTWB WORKFLOW WORKDIR   (WORKFLOW: naca0012_cs25_sweep.yaml)
set -u
gustwb=$1 workflow=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
source "$(dirname "$0")/open_mpi_env.sh"
# Four scan values and two golden-section cases; the flow solver alone confirms (3 cases), its
# grid split into 4 blocks; 250 steps (the longest gust has passed by then).
cfd='{model: cfd, grid: {generator: naca_c_grid, points_around: 129, points_normal: 33, points_wake: 21, far_field_chords: 30, max_block_cells: 1100}, flux: {plugin: hllew}, steady_iterations: 300, multigrid_levels: 3, residual_drop: 5}'
set=(--set 'sweep.values=[9, 30, 60, 107]' --set sweep.refine_cases=2
  --set "sweep.confirm_with=[$cfd]" --set time.steps=250 --set output.images=false)

# same DIR: the tables and the histories of DIR are the serial sweep's.
same() {
  local f
  for f in sweep.csv confirm.csv $(cd "$work/serial" && ls -d case_* confirm_* | sed 's|$|/history.csv|'); do
    cmp "$work/serial/$f" "$1/$f" || { echo "$f of $1 differs from the serial sweep's"; exit 1; }
  done
}

"$gustwb" run "$workflow" --output "$work/serial" --force "${set[@]}" > "$work/serial.log" 2>&1 ||
  { echo "the serial sweep failed"; cat "$work/serial.log"; exit 1; }
[ "$(ls -d "$work"/serial/confirm_* | wc -l)" -eq 3 ] && [ "$(ls -d "$work"/serial/case_* | wc -l)" -eq 6 ] ||
  { echo "the serial sweep did not run 6 cases and 3 confirmations"; ls "$work/serial"; exit 1; }

timeout 600 mpirun --oversubscribe -np 2 "$gustwb" run "$workflow" --output "$work/np2" --force \
  "${set[@]}" > "$work/np2.log" 2>&1 || { echo "the sweep at 2 ranks failed"; cat "$work/np2.log"; exit 1; }
grep -q "ranks: 2 (0: 2 blocks" "$work/np2.log" ||
  { echo "the confirmation did not spread its blocks over 2 ranks"; cat "$work/np2.log"; exit 1; }
same "$work/np2"

# Stopped in the second confirmation, resumed at 3 ranks.
mpirun --oversubscribe -np 2 "$gustwb" run "$workflow" --output "$work/stopped" --force \
  "${set[@]}" > "$work/stopped.log" 2>&1 &
pid=$!
for _ in $(seq 1 2400); do
  [ -f "$work/stopped/confirm_2/history.csv" ] && [ "$(wc -l < "$work/stopped/confirm_2/history.csv")" -ge 20 ] && break
  sleep 0.05
done
kill -TERM "$pid"
timeout 120 tail --pid="$pid" -f /dev/null || { echo "mpirun did not stop after SIGTERM"; exit 1; }
# A confirmation takes under 2 s here: on a busy machine the signal can land in the third one
# (the second finished meanwhile), which tests the same thing.
stopped_in=$(grep -o "the sweep stopped in confirmation [0-9]*" "$work/stopped.log" | grep -o "[0-9]*$")
[ -n "$stopped_in" ] && [ "$stopped_in" -ge 2 ] ||
  { echo "the sweep did not stop in confirmation 2 or 3"; cat "$work/stopped.log"; exit 1; }
timeout 600 mpirun --oversubscribe -np 3 "$gustwb" run "$workflow" --resume "$work/stopped" \
  "${set[@]}" > "$work/resumed.log" 2>&1 || { echo "resuming at 3 ranks failed"; cat "$work/resumed.log"; exit 1; }
# The signal may land in the confirmation's steady cruise (its checkpoint is the unfinished
# cruise's) or in its steps; either is a resume from the checkpoint.
grep -qE "resuming from (checkpoint step|the checkpoint of the unfinished cruise)" \
  "$work/stopped/confirm_$stopped_in/gustwb.log" ||
  { echo "confirmation $stopped_in was not resumed from its checkpoint"; cat "$work/stopped/confirm_$stopped_in/gustwb.log"; exit 1; }
same "$work/stopped"
echo "a sweep at 2 ranks, and one stopped at 2 and resumed at 3, give the serial sweep's tables and histories (stopped in confirmation $stopped_in)"
