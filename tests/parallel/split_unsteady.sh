#!/usr/bin/env bash
# Splitting a grid changes an unsteady answer only as far as the LU-SGS ordering does, which is
# less than the time step does (issue 18): the workflow's coupled history on its grid split into
# blocks differs from the unsplit run's by less than the unsplit run at dt differs from one at
# dt / 2 (a measure of the time-convergence error: BDF2's error at dt is about 4/3 of it), in CL
# and in the load factor, at every step.
#
#   split_unsteady.sh GUSTWB WORKFLOW WORKDIR MAX_BLOCK_CELLS STEPS [--set KEY=VALUE ...]
set -u
gustwb=$1 workflow=$2 work=$3 max_cells=$4 steps=$5
shift 5
extra=("$@")
rm -rf "$work" && mkdir -p "$work"
run() {
  local name=$1
  shift
  "$gustwb" run "$workflow" --output "$work/$name" --force --set output.images=false "${extra[@]}" "$@" \
    > "$work/$name.log" 2>&1 || { echo "the run '$name' failed"; cat "$work/$name.log"; exit 1; }
}
run unsplit --set "time.steps=$steps"
dt=$(sed -n 's/^  dt: *\([0-9.e+-]*\).*/\1/p' "$work/unsplit/workflow.resolved.yaml" | head -1)
[ -n "$dt" ] || { echo "no time.dt in the resolved workflow"; exit 1; }
half=$(awk -v d="$dt" 'BEGIN { printf "%.17g", d / 2 }')
run split --set "time.steps=$steps" --set "aerodynamics.grid.max_block_cells=$max_cells"
run half_step --set "time.steps=$((2 * steps))" --set "time.dt=$half"
# Each run's cruise reaches its residual drop (the split grid's multigrid once stalled at 2.6
# orders where the whole grid's falls 6: the histories then start from different cruises).
for name in unsplit split half_step; do
  if grep -q "did not reach its residual drop" "$work/$name.log"; then
    echo "the run '$name' did not converge its cruise"; grep "steady solution" "$work/$name.log"; exit 1
  fi
done
blocks=$(sed -n 's/.*grid: split into \([0-9]*\) blocks.*/\1/p' "$work/split.log")
[ -n "$blocks" ] && [ "$blocks" -ge 4 ] || { echo "the grid was not split into 4 blocks or more"; exit 1; }
# Columns by name: CL and dn [g]; step n of dt is step 2n of dt / 2.
awk -F, -v blocks="$blocks" -v steps="$steps" '
  FNR == 1 { file++; for (c = 1; c <= NF; c++) { if ($c == "CL") cl = c; if ($c == "dn [g]") dn = c }; next }
  file == 1 { a_cl[$1] = $cl; a_dn[$1] = $dn }
  file == 2 { b_cl[$1] = $cl; b_dn[$1] = $dn }
  file == 3 && $1 % 2 == 0 { c_cl[$1 / 2] = $cl; c_dn[$1 / 2] = $dn }
  function abs(x) { return x < 0 ? -x : x }
  END {
    for (n = 0; n <= steps; n++) {
      if (!(n in a_cl) || !(n in b_cl) || !(n in c_cl)) { print "step " n " is missing from a history"; exit 1 }
      s = abs(a_cl[n] - b_cl[n]); t = abs(a_cl[n] - c_cl[n]); if (s > split_cl) split_cl = s; if (t > time_cl) time_cl = t
      s = abs(a_dn[n] - b_dn[n]); t = abs(a_dn[n] - c_dn[n]); if (s > split_dn) split_dn = s; if (t > time_dn) time_dn = t
    }
    printf "split into %d blocks, %d steps: CL differs by at most %.3g (dt against dt/2: %.3g), dn by %.3g g (%.3g g)\n",
      blocks, steps, split_cl, time_cl, split_dn, time_dn
    if (!(time_cl > 0) || !(split_cl > 0)) { print "no difference to compare: the split or the half step changed nothing"; exit 1 }
    if (split_cl > time_cl || split_dn > time_dn) { print "the split run differs by more than the time step does"; exit 1 }
    print "the split history is within the time-convergence error"
  }' "$work/unsplit/history.csv" "$work/split/history.csv" "$work/half_step/history.csv"
