#!/usr/bin/env bash
# Stop a coupled run with SIGTERM part-way (in the steps, and in the steady cruise), resume it, and
# compare its history and subiteration log with those of a run that went through: they must be the
# same bytes. The stop must be
# clean (exit status 3, a checkpoint named in the log), the log of both parts kept. Then the
# other ways a run is stopped: two signals, SIGHUP, a second run into a live one, SIGKILL.
#
#   stop_and_resume.sh GUSTWB WORKFLOW WORKDIR
set -u
gustwb=$1 workflow=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
source "$(dirname "$0")/../support/signal_in_cruise.sh"

# start_and_wait NAME ROWS [OPTION...]: start a run into $work/NAME in the background (its pid in
# $pid) and wait until its history has ROWS lines.
start_and_wait() {
  "$gustwb" run "$workflow" --output "$work/$1" --force "${@:3}" > "$work/$1.log" 2>&1 &
  pid=$!
  for _ in $(seq 1 600); do
    rows=$(wc -l < "$work/$1/history.csv" 2> /dev/null || echo 0)
    [ "$rows" -ge "$2" ] && return
    sleep 0.05
  done
}

"$gustwb" run "$workflow" --output "$work/through" --force > "$work/through.log" 2>&1 ||
  { echo "the uninterrupted run failed"; cat "$work/through.log"; exit 1; }

start_and_wait stopped 122  # 120 steps in the history (past the peak dn at step 90), then stop it
kill -TERM "$pid"
wait "$pid"
status=$?
[ "$status" -eq 3 ] || { echo "the stopped run exited $status, not 3"; cat "$work/stopped.log"; exit 1; }
grep -q "stopped by a signal after step" "$work/stopped.log" ||
  { echo "no stop message"; cat "$work/stopped.log"; exit 1; }
steps=$(wc -l < "$work/stopped/history.csv")

"$gustwb" run "$workflow" --resume "$work/stopped" > "$work/resumed.log" 2>&1 ||
  { echo "the resumed run failed"; cat "$work/resumed.log"; exit 1; }
grep -q "resuming from checkpoint" "$work/resumed.log" || { echo "did not resume"; exit 1; }
# The summary is of the whole run, both parts: the same peak as the run that went through.
peak() { sed -n 's/.*done: .*peak dn = \(.*\)$/\1/p' "$1"; }
[ -n "$(peak "$work/through.log")" ] && [ "$(peak "$work/through.log")" = "$(peak "$work/resumed.log")" ] ||
  { echo "resumed summary: $(peak "$work/resumed.log"), the whole run's: $(peak "$work/through.log")"; exit 1; }
# The resumed part's log follows the first part's in gustwb.log, after a marked boundary.
[ "$(grep -c "run directory" "$work/stopped/gustwb.log")" -eq 2 ] &&
  grep -q "=== resumed ===" "$work/stopped/gustwb.log" &&
  grep -q "stopped by a signal after step" "$work/stopped/gustwb.log" ||
  { echo "gustwb.log lost its first part on resume"; cat "$work/stopped/gustwb.log"; exit 1; }
for f in history.csv subiterations.csv fields/volume.pvd fields/wall.pvd fields/wall_000400.vtp \
  fields/volume_000400/naca0012.vts; do
  cmp "$work/through/$f" "$work/stopped/$f" ||
    { echo "$f differs between the run that went through and the stopped and resumed one"; exit 1; }
done

# A stop in the steady cruise (4000 iterations here, about 2 s): it ends after an iteration with the
# checkpoint of the unfinished cruise (exit 3), and the resumed run continues the cruise to the
# convergence history, cruise.flow and history of the run that went through.
cruise=(--set aerodynamics.steady_iterations=4000 --set time.steps=20)
"$gustwb" run "$workflow" --output "$work/cruise_through" --force "${cruise[@]}" > "$work/cruise_through.log" 2>&1 ||
  { echo "the run with the long cruise failed"; cat "$work/cruise_through.log"; exit 1; }
"$gustwb" run "$workflow" --output "$work/cruise_stopped" --force "${cruise[@]}" > "$work/cruise_stopped.log" 2>&1 &
signal_in_cruise $! "$work/cruise_stopped" 500 TERM
[ "$status" -eq 3 ] && grep -q "stopped by a signal in the steady cruise after iteration" "$work/cruise_stopped.log" &&
  grep -q "checkpoint 0 (the unfinished cruise)" "$work/cruise_stopped.log" ||
  { echo "the cruise stopped by SIGTERM: exit $status, or no stop in the cruise"; cat "$work/cruise_stopped.log"; exit 1; }
[ ! -e "$work/cruise_stopped/cruise.flow" ] || { echo "a stopped cruise wrote cruise.flow"; exit 1; }
cruise_rows=$(($(wc -l < "$work/cruise_stopped/convergence.csv") - 1))
"$gustwb" run "$workflow" --resume "$work/cruise_stopped" "${cruise[@]}" > "$work/cruise_resumed.log" 2>&1 ||
  { echo "resuming the unfinished cruise failed"; cat "$work/cruise_resumed.log"; exit 1; }
grep -q "the steady cruise continues from its checkpoint: iteration $cruise_rows," "$work/cruise_resumed.log" ||
  { echo "the resumed cruise did not continue at iteration $cruise_rows"; cat "$work/cruise_resumed.log"; exit 1; }
for f in convergence.csv cruise.flow history.csv subiterations.csv; do
  cmp "$work/cruise_through/$f" "$work/cruise_stopped/$f" ||
    { echo "$f of the cruise stopped and resumed differs from the run that went through"; exit 1; }
done

# A finished run taken further: 200 steps, then resumed to the workflow's 400, the same history as
# the run that went through; a resume that would change the past (dt) is refused by key.
"$gustwb" run "$workflow" --output "$work/extended" --force --set time.steps=200 > "$work/extended.log" 2>&1 &&
  "$gustwb" run "$workflow" --resume "$work/extended" > "$work/extended2.log" 2>&1 ||
  { echo "extending a finished run failed"; cat "$work/extended2.log"; exit 1; }
cmp "$work/through/history.csv" "$work/extended/history.csv" ||
  { echo "the extended run's history differs from the run that went through"; exit 1; }
if "$gustwb" run "$workflow" --resume "$work/extended" --set time.dt=0.05 > "$work/refused.log" 2>&1; then
  echo "a resume that changes dt was taken"; exit 1
fi
grep -q "in a key that shaped what was computed: time.dt: 0.1 in the run, 0.05 given" "$work/refused.log" ||
  { echo "no key-by-key refusal"; cat "$work/refused.log"; exit 1; }

# Everything a run writes is gustwb's own: --force into a finished run (with images and plots)
# keeps nothing.
"$gustwb" run "$workflow" --output "$work/through" --force --set output.images=true > "$work/again.log" 2>&1 ||
  { echo "the run with images failed"; cat "$work/again.log"; exit 1; }
"$gustwb" run "$workflow" --output "$work/through" --force > "$work/again.log" 2>&1 ||
  { echo "the forced run failed"; cat "$work/again.log"; exit 1; }
if grep -q "kept what it did not write" "$work/again.log"; then
  echo "--force kept files a run wrote: $(grep "kept what" "$work/again.log")"; exit 1
fi

# Two signals back to back (SIGINT, SIGTERM): the second stops the run at once, without the step's end or a
# checkpoint (still exit 3).
start_and_wait twice 12
kill -INT "$pid"; kill -TERM "$pid"  # two kinds: signals of one kind may merge while pending
wait "$pid"
status=$?
[ "$status" -eq 3 ] || { echo "the twice-signalled run exited $status, not 3"; exit 1; }
if grep -q "stopped by a signal after step" "$work/twice.log"; then
  echo "the second signal did not stop the run at once"; exit 1
fi
grep -q "a second stop signal: gustwb stops at once" "$work/twice.log" &&
  grep -q "a second stop signal: gustwb stops at once" "$work/twice/gustwb.log" ||
  { echo "the second signal left no word on the console or in the log"; exit 1; }

# SIGHUP (a dropped ssh session) stops like SIGTERM: after the step, with a checkpoint.
start_and_wait hangup 12
kill -HUP "$pid"
wait "$pid"
status=$?
[ "$status" -eq 3 ] && grep -q "stopped by a signal after step" "$work/hangup.log" ||
  { echo "SIGHUP: exit $status, or no clean stop"; cat "$work/hangup.log"; exit 1; }

# A live run's directory is locked: a second run with --force into it is refused (exit 1) and
# takes nothing away; SIGKILL of the run takes its private display server with it.
start_and_wait live 12 --set output.images=true
if "$gustwb" run "$workflow" --output "$work/live" --force > "$work/second.log" 2>&1; then
  echo "a second run got into a live run's directory"; exit 1
fi
grep -q "is in use by a running gustwb (pid $pid)" "$work/second.log" ||
  { echo "no lock message"; cat "$work/second.log"; exit 1; }
xvfb=$(sed -n 's/.*a private Xvfb on :[0-9]* (pid \([0-9]*\)).*/\1/p' "$work/live.log")
kill -KILL "$pid"
wait "$pid" 2> /dev/null
if [ -n "$xvfb" ]; then
  for _ in $(seq 1 50); do kill -0 "$xvfb" 2> /dev/null || break; sleep 0.1; done
  if kill -0 "$xvfb" 2> /dev/null; then echo "Xvfb $xvfb outlived a SIGKILLed gustwb"; exit 1; fi
fi
[ -f "$work/live/history.csv" ] || { echo "the refused run removed the live run's history"; exit 1; }
echo "stopped after $((steps - 2)) steps (exit 3), resumed: history.csv, subiterations.csv and the field series identical, the log appended; stopped in the cruise after iteration $cruise_rows and resumed: the same convergence, cruise and history; a second signal stops at once and says so; SIGHUP stops cleanly; a finished run extends; a live run's directory is locked${xvfb:+; its Xvfb died with it}"
