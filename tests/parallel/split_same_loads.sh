#!/usr/bin/env bash
# Splitting a grid changes the answer only as far as the LU-SGS ordering does (issue 18): the
# workflow's steady solution on its grid split into blocks (run on 2 threads) has the cruise
# loads of the unsplit run's history to 1e-8 relative.
#
#   split_same_loads.sh GUSTWB WORKFLOW UNSPLIT_RUN_DIR WORKDIR MAX_BLOCK_CELLS
set -u
gustwb=$1 workflow=$2 unsplit=$3 work=$4 max_cells=$5
"$gustwb" run "$workflow" --output "$work" --force --set "aerodynamics.grid.max_block_cells=$max_cells" \
  --set parallel.threads=2 --set time.steps=0 --set output.images=false > "$work.log" 2>&1 ||
  { echo "the split run failed"; cat "$work.log"; exit 1; }
blocks=$(sed -n 's/.*grid: split into \([0-9]*\) blocks.*/\1/p' "$work.log")
[ -n "$blocks" ] && [ "$blocks" -ge 4 ] || { echo "the grid was not split into 4 blocks or more"; exit 1; }
# The cruise row (step 0): CL, CD, Cm.
row() { sed -n 2p "$1/history.csv" | cut -d, -f4-6; }
paste -d, <(row "$unsplit" | tr , '\n') <(row "$work" | tr , '\n') | awk -F, -v blocks="$blocks" '
  { d = $1 - $2; if (d < 0) d = -d; s = $1 < 0 ? -$1 : $1; if (d > 1e-8 * s) bad = bad " " NR ": " $1 " against " $2 }
  END { if (bad != "") { print "the split loads differ:" bad; exit 1 }
        print "split into " blocks " blocks: CL, CD and Cm within 1e-8 of the unsplit run" }'
