#!/usr/bin/env bash
# The same blocks give the same bits at any thread count (DESIGN.md, Parallel; issue 18): a
# coupled run at parallel.threads 1, 2 and 3 writes the same bytes (history, subiterations, the
# cruise's convergence and flow, the last checkpoint, the wall field), and a run stopped at one
# thread count and resumed at another gives the history of the run that went through.
#
#   threads_same_bits.sh GUSTWB WORKFLOW WORKDIR [--set KEY=VALUE ...]
set -u
gustwb=$1 workflow=$2 work=$3
shift 3
rm -rf "$work" && mkdir -p "$work"

set_args=("$@")
for t in 1 2 3; do
  "$gustwb" run "$workflow" --output "$work/t$t" --force --set "parallel.threads=$t" \
    "${set_args[@]}" > "$work/t$t.log" 2>&1 ||
    { echo "the run at $t threads failed"; cat "$work/t$t.log"; exit 1; }
done
grep -q "threads: 2 (" "$work/t2.log" || { echo "the run at 2 threads did not spread its blocks"; cat "$work/t2.log"; exit 1; }
checkpoint=$(cd "$work/t1" && ls checkpoints/*.ckpt | tail -1)
for t in 2 3; do
  for f in history.csv subiterations.csv convergence.csv cruise.flow "$checkpoint" \
    fields/wall.pvd; do
    cmp "$work/t1/$f" "$work/t$t/$f" || { echo "$f differs between 1 and $t threads"; exit 1; }
  done
done

# Half the steps at one thread, the rest resumed at two.
steps=$(sed -n 's/^  steps: \([0-9]*\).*/\1/p' "$work/t1/workflow.resolved.yaml" | head -1)
"$gustwb" run "$workflow" --output "$work/split" --force --set parallel.threads=1 \
  --set "time.steps=$((steps / 2))" "${set_args[@]}" > "$work/split.log" 2>&1 &&
  "$gustwb" run "$workflow" --resume "$work/split" --set parallel.threads=2 "${set_args[@]}" \
    > "$work/split2.log" 2>&1 ||
  { echo "the run resumed at 2 threads failed"; cat "$work/split.log" "$work/split2.log"; exit 1; }
grep -q "resuming from checkpoint step $((steps / 2))" "$work/split2.log" ||
  { echo "did not resume at step $((steps / 2))"; cat "$work/split2.log"; exit 1; }
cmp "$work/t1/history.csv" "$work/split/history.csv" ||
  { echo "the run resumed at 2 threads differs from the one that went through"; exit 1; }
echo "the same bytes at 1, 2 and 3 threads, and resumed at 2 from 1 ($steps steps)"
