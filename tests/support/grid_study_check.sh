#!/usr/bin/env bash
# grid_study_check.sh TABLE RUN_R0 RUN_R1: the NACA 0012 grid study (docs/naca0012_grid_study.md).
#  1. The runs CI can afford, refinement 0 and 1 with the far-field vortex, reproduce the table's
#     rows (their convergence.csv's last CL and CD within 1e-6: both are run to 12 orders, where
#     the loads move less than 1e-8 over the last hundred cycles).
#  2. The table's Richardson extrapolation from its three finest levels (refinement 0, 1, 2):
#     with the vortex within the published continuum values' band (Vassberg and Jameson 2010,
#     Table 11: CL 0.348226-0.356209, CD 0.022453-0.022685) widened by 0.5 %; without it, CD
#     within 1 % of CFL3D's uncorrected 0.022501, and the lift the correction adds (corrected
#     minus uncorrected continuum CL) within 30 % of CFL3D's own at 150 chords (0.351597 -
#     0.348226 = 0.003371). The lift lost to an uncorrected far field goes as c / R_eff, and the
#     C-grid's domain (a semicircle 150.5 c about mid-chord, then a rectangle to an outflow
#     150 c aft, its corners 212 c out) is not CFL3D's 150-chord O-mesh. The uncorrected CL
#     itself is not held to CFL3D's: gustwb's continuum CL sits at FLO82's (corrected, within
#     0.05 %), 1.4 % above CFL3D's corrected one, and so its uncorrected CL 1.5 % above CFL3D's
#     (docs/naca0012_grid_study.md).
set -u
table=$1 run0=$2 run1=$3
last() {  # last() FILE COLUMN
  awk -F, -v col="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == col) c = i; next }
                       { v = $c } END { print v }' "$1"
}
awk -F, -v cl0="$(last "$run0/convergence.csv" CL)" -v cd0="$(last "$run0/convergence.csv" CD)" \
        -v cl1="$(last "$run1/convergence.csv" CL)" -v cd1="$(last "$run1/convergence.csv" CD)" '
  function abs(x) { return x < 0 ? -x : x }
  # Richardson from three levels a factor 2 apart, coarse to fine: the observed order p and the
  # extrapolated value.
  function rich(f1, f2, f3, what,   r, p) {
    r = (f1 - f2) / (f2 - f3)
    if (r <= 0) { printf "%s: not monotone (%.6f %.6f %.6f)\n", what, f1, f2, f3; bad = 1; return f3 }
    p = log(r) / log(2)
    order[what] = p
    return f3 + (f3 - f2) / (2 ^ p - 1)
  }
  function within(v, lo, hi, what) {
    ok = v >= lo && v <= hi
    printf "%s = %.6f (order %.2f), allowed [%.6f, %.6f]%s\n", what, v, order[what], lo, hi,
           ok ? "" : "  FAILS"
    if (!ok) bad = 1
  }
  /^#/ || /^far_field_vortex/ { next }
  { cl[$1, $2] = $8; cd[$1, $2] = $9 }
  END {
    if (abs(cl["on", 0] - cl0) > 1e-6 || abs(cd["on", 0] - cd0) > 1e-6 ||
        abs(cl["on", 1] - cl1) > 1e-6 || abs(cd["on", 1] - cd1) > 1e-6) {
      printf "the runs differ from the table: R0 CL %s CD %s (table %s %s), R1 CL %s CD %s (table %s %s)\n",
             cl0, cd0, cl["on", 0], cd["on", 0], cl1, cd1, cl["on", 1], cd["on", 1]
      bad = 1
    } else printf "R0 and R1 reproduce the table: CL %s %s, CD %s %s\n", cl0, cl1, cd0, cd1
    within(rich(cl["on", 0], cl["on", 1], cl["on", 2], "CL (vortex)"), 0.348226 * 0.995,
           0.356209 * 1.005, "CL (vortex)")
    within(rich(cd["on", 0], cd["on", 1], cd["on", 2], "CD (vortex)"), 0.022453 * 0.995, 0.022685 * 1.005, "CD (vortex)")
    cl_on = rich(cl["on", 0], cl["on", 1], cl["on", 2], "CL (vortex)")
    cl_off = rich(cl["off", 0], cl["off", 1], cl["off", 2], "CL (no vortex)")
    order["CL added by the vortex"] = order["CL (no vortex)"]
    within(cl_on - cl_off, 0.003371 * 0.7, 0.003371 * 1.3, "CL added by the vortex")
    within(rich(cd["off", 0], cd["off", 1], cd["off", 2], "CD (no vortex)"), 0.022501 * 0.99, 0.022501 * 1.01, "CD (no vortex)")
    exit bad
  }' "$table"
