# NACA 0012 at M 0.5, alpha 0, inviscid, on the naca_c_grid generator's default grid (only the
# generator is named): the flow is subcritical and shock-free, so the exact drag is zero and any
# drag the solver reports is spurious entropy made by the grid or the scheme. Issue 20: the
# generator's old default (far-field line ends evenly by index, lines 47 deg off the wall normal
# at mid-chord) gave 25.3 counts; the default now gives 0.62. The symmetric section at alpha 0 was
# also the slowest to converge (8.2 orders in 3000 cycles: a mode on the wake cut's needle cells,
# 1e4 long for their height and coupled across the cut only explicitly); with the cut's cells
# kept below an aspect ratio of 200 (wake_aspect_ratio) it falls 12 orders in 1261 cycles.
# CI holds both: 12 orders, and CD < 1 count at the last cycle (tests/CMakeLists.txt).
case: naca0012_subcritical_drag
reference: {mach: 0.5, altitude_m: 0, alpha_deg: 0, chord_m: 1.0, area_m2: 1.0,
            moment_point_m: [0.25, 0, 0]}
aerodynamics:
  model: cfd
  grid: {generator: naca_c_grid}
  steady_iterations: 2000
  multigrid_levels: 4
  residual_drop: 12
time: {dt: 0.05, steps: 0}
