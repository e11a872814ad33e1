# NACA 0012 at M 0.8, alpha 1.25 deg, inviscid (AGARD AR-211 test case 1): the steady Euler
# solution on a generated 257 x 65 C-grid whose far field is 50 chords away, with the paper's
# modified HLLEW flux, third-order MUSCL and LU-SGS. The section is Vassberg and Jameson's (the
# NACA 0012 equation extended to a sharp trailing edge at x = 1.0089304, reference chord 1) and
# the far field carries the point vortex of the section's lift (far_field_vortex: auto), so the
# loads compare with the grid-converged ones of their study (J. Aircraft 47(4), 2010; Table 11 as
# quoted by public verification suites): 10 orders in 586 cycles, CL 0.3555, CD 0.02335,
# Cm -0.0391, against gustwb's own grid-converged 0.3564 and 0.02275 (docs/naca0012_grid_study.md:
# 0.25 % and 2.6 % off) and the published 0.3516-0.3562, 0.02268-0.02269, -0.0378 to -0.0388
# (CFL3D and FLO82 with the correction). Before issue 20 (closed trailing edge, no vortex, grid
# lines ending evenly by index) this case gave CL 0.3301, CD 0.02520 in 1297 cycles on a grid of
# as many cells. The aerofoil is held fixed
# and the air is still (no structure, no gust): time.steps = 0 asks for the steady (cruise)
# solution only.
#
#   gustwb run workflows/naca0012_euler_m08.yaml
#
# The run directory holds convergence.csv (residual and loads per iteration) and surface.csv
# (Cp on the wall). Lengths are in chords: chord_m = 1 and area_m2 = 1 make the coefficients
# per unit span.
case: naca0012_euler_m08
reference:
  mach: 0.8
  altitude_m: 0
  alpha_deg: 1.25
  chord_m: 1.0
  area_m2: 1.0
  moment_point_m: [0.25, 0, 0]   # quarter chord
aerodynamics:
  model: cfd
  grid:
    generator: naca_c_grid
    naca: "0012"
    trailing_edge: sharp
    points_around: 257
    points_normal: 65
    points_wake: 25
    far_field_chords: 50
    wall_spacing_chords: 0.002
  flux:
    plugin: hllew
  reconstruction: muscl3
  steady_iterations: 3000        # multigrid cycles
  multigrid_levels: 4
  multigrid_damping: 0.5         # at 0.7 the weak lower-surface shock holds the residual at 1e-2
  residual_drop: 10
time:
  dt: 0.05
  steps: 0
