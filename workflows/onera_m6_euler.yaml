# ONERA M6 wing, AGARD AR-138 case B1 (Schmitt and Charpin 1979), run 2308: M 0.8395, alpha
# 3.06 deg, inviscid. The half wing from its symmetry plane on a generated C-H grid (the
# geometry section below: the ONERA CAD's planform, the streamwise root section in
# share/airfoils/onera_m6.dat at every station, a flat tip at the last section), steady Euler
# with the paper's HLLEW flux, third-order MUSCL, LU-SGS and multigrid.
#
#   gustwb run workflows/onera_m6_euler.yaml
#
# writes spanload.csv (c_l c / c_ref and c_m along the span), sections.csv (Cp cut at the seven
# pressure stations) with plots/cp_eta_*.png drawn over the measured taps of
# share/experiments/onera_m6_2308_cp.dat, grid_quality.txt, and the loads in the log: CL, CD and
# Cm of the whole wing (area_m2 is both halves': a half model carries half of it), the root's
# bending and torsion moments.
#
# The shock positions and Cp RMS per station against the taps:
#   build/bin/onera_m6_experiment_check runs/onera_m6_euler/sections.csv \
#       share/experiments/onera_m6_2308_cp.dat 0.03 0.15 0.20 0.44 0.65 0.80 0.90
# (the shock within 3 % chord, the issue's; the Euler RMS has no bound there, 0.15 flags a broken
# run. Medium: 1.7-2.7 % chord at 0.20-0.65, 3.8-3.9 % at 0.80-0.90, RMS 0.10-0.13; fine: within
# 3.0 % at all five, RMS 0.08-0.10).
#
# level: medium (160 x 32 x 48 cells, 245760) is the case; coarse (30720) runs in CI in about a
# minute and fine (1.97e6) is the Richardson level: one key, or --set aerodynamics.grid.level=.
case: onera_m6_euler
reference:
  mach: 0.8395
  altitude_m: 0
  alpha_deg: 3.06
  chord_m: 0.64607                 # the experiment's mean aerodynamic chord
  area_m2: 1.51499                 # both halves of the CAD planform (0.757495 m^2 a side)
  moment_point_m: [0.16152, 0, 0]  # a quarter of the mean chord from the apex
geometry:
  model: half
  wing:
    tip: flat
    stations:
      - {leading_edge_m: [0, 0, 0], chord_m: 0.810491, section: table,
         section_file: ../share/airfoils/onera_m6.dat}
      - {leading_edge_m: [0.690670, 1.1963, 0], chord_m: 0.455914, section: table,
         section_file: ../share/airfoils/onera_m6.dat}   # leading edge swept 30.0 deg
aerodynamics:
  model: cfd
  grid:
    generator: wing_c_h
    level: medium
    wall_spacing_chords: 0.001     # the fine level's first cell (medium 0.002, coarse 0.004)
    wake_sheet_rows: 3             # the trailing vortex sheet's cells, the flux's entropy_fix_sheet
  flux:
    plugin: hllew
  steady_iterations: 1200          # W-cycles; the loads hold 4 digits after 200
  multigrid_levels: 4
  residual_drop: 8                 # medium: 881 cycles (wake_sheet_rows; without, it stalls)
  cfl: 50
  loads:
    section_eta: [0.20, 0.44, 0.65, 0.80, 0.90, 0.96, 0.99]
    experiment_cp: ../share/experiments/onera_m6_2308_cp.dat
time:
  dt: 0.05
  steps: 0
