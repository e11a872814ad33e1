#!/usr/bin/env bash
# last_value.sh FILE COLUMN LO HI: the value of a CSV's COLUMN (by its header name) in its last
# row must lie in [LO, HI]; prints it.
set -u
file=$1 column=$2 lo=$3 hi=$4
awk -F, -v col="$column" -v lo="$lo" -v hi="$hi" '
  NR == 1 { for (i = 1; i <= NF; ++i) if ($i == col) c = i;
            if (!c) { print "no column \"" col "\" in " FILENAME; exit 2 } next }
  { v = $c; n = NR }
  END { if (!c) exit 2; if (!n) { print "no rows in " FILENAME; exit 2 }
        printf "last %s = %.8g\n", col, v; exit (v >= lo && v <= hi) ? 0 : 1 }
' "$file"
