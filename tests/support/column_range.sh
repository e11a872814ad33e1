#!/usr/bin/env bash
# column_range.sh FILE COLUMN LO HI: the largest |value| of a history CSV's COLUMN (by its header
# name) must lie in [LO, HI]; prints it.
set -u
file=$1 column=$2 lo=$3 hi=$4
awk -F, -v col="$column" -v lo="$lo" -v hi="$hi" '
  NR == 1 { for (i = 1; i <= NF; ++i) if ($i == col) c = i;
            if (!c) { print "no column \"" col "\" in " FILENAME; exit 2 } next }
  { v = $c < 0 ? -$c : $c; if (v > m) m = v }
  END { if (!c) exit 2; printf "largest |%s| = %.6g\n", col, m; exit (m >= lo && m <= hi) ? 0 : 1 }
' "$file"
