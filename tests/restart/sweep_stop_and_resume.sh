#!/usr/bin/env bash
# Stop a sweep with SIGTERM in its second case (once the case's history has rows), resume it,
# and compare its sweep.csv and every case's history with those of a sweep that went through:
# the same bytes. The stop must be clean (exit 3, the sweep naming the case it stopped in and
# how to continue).
#
#   sweep_stop_and_resume.sh GUSTWB WORKFLOW WORKDIR
set -u
gustwb=$1 workflow=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
set_steps=(--set time.steps=20000)

"$gustwb" run "$workflow" --output "$work/through" "${set_steps[@]}" > "$work/through.log" 2>&1 ||
  { echo "the uninterrupted sweep failed"; cat "$work/through.log"; exit 1; }

"$gustwb" run "$workflow" --output "$work/stopped" "${set_steps[@]}" > "$work/stopped.log" 2>&1 &
pid=$!
for _ in $(seq 1 1200); do
  rows=$(wc -l < "$work/stopped/case_2/history.csv" 2> /dev/null || echo 0)
  [ "$rows" -ge 1000 ] && break
  sleep 0.02
done
kill -TERM "$pid"
wait "$pid"
status=$?
if [ "$status" -ne 3 ]; then
  echo "the stopped sweep exited $status, expected 3"; cat "$work/stopped.log"; exit 1
fi
grep -q "the sweep stopped in case 2 .*--resume $work/stopped\` continues it" "$work/stopped.log" ||
  { echo "the stopped sweep did not say where it stopped and how to continue"; cat "$work/stopped.log"; exit 1; }
"$gustwb" run "$workflow" --resume "$work/stopped" "${set_steps[@]}" > "$work/resumed.log" 2>&1 ||
  { echo "the resumed sweep failed"; cat "$work/resumed.log"; exit 1; }
for f in sweep.csv case_1/history.csv case_2/history.csv case_5/history.csv; do
  cmp "$work/through/$f" "$work/stopped/$f" || { echo "$f differs"; exit 1; }
done
echo "stopped in case 2 and resumed: sweep.csv and the cases' histories are the same bytes"
