#!/usr/bin/env bash
# The same blocks give the same bits at any thread or rank count (DESIGN.md, Parallel; issue
# 18): a coupled run as one process with one thread, then
#   threads: with parallel.threads 2 and 3,
#   ranks:   under mpirun -np 2, 3 and 4 (oversubscribed where the machine has fewer cores),
# writes the same bytes (history, subiterations, the cruise's convergence, flow and surface, the
# last checkpoint, every field file); and a run stopped half-way and resumed at another count
# (threads: 1 -> 2; ranks: np 2 -> np 3) gives the history of the run that went through.
#
#   same_bits.sh GUSTWB WORKFLOW WORKDIR threads|ranks [--set KEY=VALUE ...]
set -u
gustwb=$1 workflow=$2 work=$3 mode=$4
shift 4
extra=("$@")
rm -rf "$work" && mkdir -p "$work"
source "$(dirname "$0")/open_mpi_env.sh"

# launch COUNT ARGS...: gustwb with COUNT threads or ranks.
launch() {
  local count=$1
  shift
  if [ "$mode" = ranks ] && [ "$count" -gt 1 ]; then
    timeout 600 mpirun --oversubscribe -np "$count" "$gustwb" "$@"
  elif [ "$mode" = ranks ]; then
    "$gustwb" "$@"
  else
    "$gustwb" "$@" --set "parallel.threads=$count"
  fi
}

counts=(1 2 3)
[ "$mode" = ranks ] && counts=(1 2 3 4)
for n in "${counts[@]}"; do
  launch "$n" run "$workflow" --output "$work/n$n" --force "${extra[@]}" > "$work/n$n.log" 2>&1 ||
    { echo "the run at $n $mode failed"; cat "$work/n$n.log"; exit 1; }
done
if [ "$mode" = ranks ]; then
  grep -q "ranks: 2 (" "$work/n2.log" || { echo "the run at 2 ranks did not spread its blocks"; cat "$work/n2.log"; exit 1; }
  # The end of the log: each rank's message seconds and peak memory (a rank's share of the storage).
  for r in 0 1; do
    grep -Eq "rank $r: [0-9.]+ s in halo messages, [0-9.]+ s in shared block data, peak memory [1-9][0-9]* MiB" "$work/n2.log" ||
      { echo "the run at 2 ranks does not give rank $r's timing and peak memory"; cat "$work/n2.log"; exit 1; }
  done
else
  grep -q "threads: 2 (" "$work/n2.log" || { echo "the run at 2 threads did not spread its blocks"; cat "$work/n2.log"; exit 1; }
fi
# blocks.csv says where each block ran: at 2, on both ranks (or threads).
column=7
[ "$mode" = threads ] && column=8
[ "$(awk -F, -v c=$column 'NR > 1 { seen[$c] = 1 } END { print length(seen) }' "$work/n2/blocks.csv")" -eq 2 ] ||
  { echo "blocks.csv of the run at 2 $mode does not spread the blocks over two"; cat "$work/n2/blocks.csv"; exit 1; }
# Every other file the run writes (not its log, lock and resolved workflow, which name the count).
files=$(cd "$work/n1" && find . -type f ! -name gustwb.log ! -name .gustwb.lock ! -name workflow.resolved.yaml ! -name blocks.csv | sort)
[ "$(echo "$files" | grep -c ckpt)" -ge 1 ] && [ "$(echo "$files" | grep -c fields/)" -ge 2 ] ||
  { echo "the run wrote no checkpoint or fields: $files"; exit 1; }
for n in "${counts[@]:1}"; do
  for f in $files; do
    cmp "$work/n1/$f" "$work/n$n/$f" || { echo "$f differs between 1 and $n $mode"; exit 1; }
  done
done

# Half the steps at one count, the rest resumed at another (a steady run: nothing to resume).
first=1 then=2
[ "$mode" = ranks ] && first=2 then=3
steps=$(sed -n 's/^  steps: \([0-9]*\).*/\1/p' "$work/n1/workflow.resolved.yaml" | head -1)
if [ "$steps" -lt 2 ]; then
  echo "the same bytes at ${counts[*]} $mode, and resumed at: a steady run, none"
  exit 0
fi
launch "$first" run "$workflow" --output "$work/split" --force "${extra[@]}" \
  --set "time.steps=$((steps / 2))" > "$work/split.log" 2>&1 &&
  launch "$then" run "$workflow" --resume "$work/split" "${extra[@]}" > "$work/split2.log" 2>&1 ||
  { echo "the run resumed at $then $mode failed"; cat "$work/split.log" "$work/split2.log"; exit 1; }
grep -q "resuming from checkpoint step $((steps / 2))" "$work/split2.log" ||
  { echo "did not resume at step $((steps / 2))"; cat "$work/split2.log"; exit 1; }
cmp "$work/n1/history.csv" "$work/split/history.csv" ||
  { echo "the run resumed at $then $mode differs from the one that went through"; exit 1; }
echo "the same bytes at ${counts[*]} $mode, and resumed at $then from $first ($steps steps)"
