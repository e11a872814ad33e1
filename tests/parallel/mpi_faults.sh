#!/usr/bin/env bash
# Faults of an MPI run (issue 18): SIGTERM to mpirun stops every rank after the same step with one
# checkpoint (when a step takes less than the second Open MPI waits before SIGKILL), which a run
# at another rank count resumes to the history of a run that went through; a rank killed with
# SIGKILL makes mpirun fail instead of hang; a flow that diverges on one rank's block stops every
# rank with that rank, block and cell named (exit 2); SIGUSR1 stops steps of any length with a
# checkpoint and exit 3.
#
#   mpi_faults.sh GUSTWB WORKFLOW WORKDIR   (WORKFLOW: a coupled 3D run; split into 8 blocks here)
set -u
gustwb=$1 workflow=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
source "$(dirname "$0")/open_mpi_env.sh"
split=(--set aerodynamics.grid.max_block_cells=4000)

# start NAME ROWS ARGS...: mpirun -np 2 in the background (pid in $pid) until history has ROWS.
start() {
  local name=$1 rows=$2
  shift 2
  mpirun --oversubscribe -np 2 "$gustwb" run "$workflow" --output "$work/$name" --force \
    "${split[@]}" "$@" > "$work/$name.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 1200); do
    [ -f "$work/$name/history.csv" ] && [ "$(wc -l < "$work/$name/history.csv")" -ge "$rows" ] && return
    sleep 0.05
  done
  echo "$name never wrote $rows rows"; cat "$work/$name.log"; exit 1
}

# 1. SIGTERM: one checkpoint, every rank at the same step; resumed at 3 ranks.
"$gustwb" run "$workflow" --output "$work/through" --force "${split[@]}" --set time.steps=80 \
  > "$work/through.log" 2>&1 || { echo "the serial run failed"; cat "$work/through.log"; exit 1; }
start stopped 6 --set time.steps=400
kill -TERM "$pid"
timeout 120 tail --pid="$pid" -f /dev/null || { echo "mpirun did not stop after SIGTERM"; exit 1; }
grep -q "stopped by a signal after step" "$work/stopped.log" ||
  { echo "no stop message"; cat "$work/stopped.log"; exit 1; }
step=$(sed -n 's/.*stopped by a signal after step \([0-9]*\) .*/\1/p' "$work/stopped.log")
[ "$step" -lt 80 ] || { echo "stopped only at step $step"; exit 1; }
[ "$(ls "$work/stopped/checkpoints" | grep -c "step_$(printf %010d "$step").ckpt")" -eq 1 ] ||
  { echo "no checkpoint of step $step"; ls "$work/stopped/checkpoints"; exit 1; }
timeout 300 mpirun --oversubscribe -np 3 "$gustwb" run "$workflow" --resume "$work/stopped" \
  "${split[@]}" --set time.steps=80 > "$work/resumed.log" 2>&1 ||
  { echo "resuming at 3 ranks failed"; cat "$work/resumed.log"; exit 1; }
cmp "$work/through/history.csv" "$work/stopped/history.csv" ||
  { echo "the run stopped at 2 ranks and resumed at 3 differs from the serial one"; exit 1; }

# 2. SIGKILL to one rank: mpirun ends, with a failure, within a minute.
start killed 4 --set time.steps=400
victim=$(pgrep -P "$pid" -f "gustwb run" | tail -1)
[ -n "$victim" ] || victim=$(pgrep -f "gustwb run $workflow --output $work/killed" | tail -1)
kill -KILL "$victim"
timeout 60 tail --pid="$pid" -f /dev/null || { echo "mpirun hung after a rank was killed"; exit 1; }
wait "$pid" && { echo "mpirun succeeded though a rank was killed"; exit 1; }

# 3. The flow diverges in the first step (a gust of 1500 m/s): exit 2, the block and cell named.
timeout 120 mpirun --oversubscribe -np 2 "$gustwb" run "$workflow" --output "$work/diverged" \
  --force "${split[@]}" --set time.dt=0.5 \
  --set 'gust={plugin: sharp_edged, amplitude_m_s: 1500, start_chords: 100}' \
  > "$work/diverged.log" 2>&1
status=$?
[ "$status" -eq 2 ] || { echo "a diverged flow under mpirun exited $status, not 2"; cat "$work/diverged.log"; exit 1; }
grep -q "flow solver: block 'wing[.a-z0-9]*' cell ([0-9, ]*) has density" "$work/diverged.log" ||
  { echo "the divergence was not named"; cat "$work/diverged.log"; exit 1; }
# 4. SIGUSR1 to mpirun, with steps longer than the second Open MPI gives the ranks after it
#    forwards a SIGTERM: mpirun forwards SIGUSR1 and waits, every rank stops after the same step
#    with one checkpoint, and mpirun exits with their status, 3.
start slow 3 --set time.steps=400 --set time.subiterations=60
kill -USR1 "$pid"
timeout 300 tail --pid="$pid" -f /dev/null || { echo "mpirun did not stop after SIGUSR1"; exit 1; }
wait "$pid"
status=$?
[ "$status" -eq 3 ] || { echo "mpirun exited $status after SIGUSR1, not 3"; cat "$work/slow.log"; exit 1; }
slow_step=$(sed -n 's/.*stopped by a signal after step \([0-9]*\) .*/\1/p' "$work/slow.log")
[ -n "$slow_step" ] || { echo "no stop message after SIGUSR1"; cat "$work/slow.log"; exit 1; }
[ -f "$work/slow/checkpoints/step_$(printf %010d "$slow_step").ckpt" ] ||
  { echo "no checkpoint of step $slow_step after SIGUSR1"; ls "$work/slow/checkpoints"; exit 1; }
seconds=$(sed -n 's/.*elapsed, \([0-9.]*\) s a step.*/\1/p' "$work/slow.log" | tail -1)
echo "stopped at step $step by SIGTERM and resumed at 3 ranks to the serial history; a killed rank and a diverged flow end mpirun; SIGUSR1 stopped steps of ${seconds:-?} s at step $slow_step with exit 3"
