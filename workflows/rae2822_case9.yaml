# RAE 2822, AGARD AR-138 case 9 (Cook, McDonald and Firmin 1979): M 0.734, alpha 2.54 deg (the
# tunnel's 0.740 and 3.19 deg as corrected there for the walls), Re = 6.5e6 on the chord,
# transition tripped at 3 % chord (run fully turbulent here). Thin-layer Navier-Stokes with
# Baldwin-Lomax on a C-grid built round the published ordinates (share/airfoils/rae2822.dat):
# first cell at y+ of about 1 (4.1e-6 c), lines normal to the wall over its first 0.3 c and ending
# on the far field where the wall normal points, the wake cut's first cell growing to 0.04 c at
# the outflow. Steady only.
#
#   gustwb run workflows/rae2822_case9.yaml
#
# LU-SGS takes the wall-normal lines implicitly (the wake's lines joined through the cut): 1500
# single-grid iterations with the model live, then the eddy viscosity held (Baldwin-Lomax's
# switches otherwise keep the residual in a limit cycle 2-4 orders down) and 3-level V-cycles to
# a 10-order drop, 4734 iterations in all (point LU-SGS stalls 4.4 orders down; lines on one grid
# need 10718 iterations). The far field carries the point vortex of the section's lift
# (far_field_vortex: auto; issue 20). Measured: CL 0.794, CD 0.0163, Cm -0.097 against the
# experiment's 0.803, 0.0168, -0.099 (1.1, 3.2 and 2.2 % low; without the vortex 0.783, 0.0165,
# -0.097); the upper-surface shock's steepest rise at 57.1 % chord against the experiment's
# 56.3 %, Cp within an RMS of 0.063 of its 52 upper taps
# (share/experiments/rae2822_case9_cp_upper.dat; ctest checks both). surface.csv has Cp and the
# skin friction along the section; the log names the cell with the largest residual.
case: rae2822_case9
reference:
  mach: 0.734
  altitude_m: 0
  alpha_deg: 2.54
  chord_m: 0.38013            # Re = rho V c / mu = 6.5e6 at sea level, M 0.734
  area_m2: 0.38013
  moment_point_m: [0.095033, 0, 0]   # quarter chord
aerodynamics:
  model: cfd
  grid:
    generator: airfoil_c_grid
    section_file: ../share/airfoils/rae2822.dat
    points_around: 257
    points_normal: 97
    points_wake: 41
    far_field_chords: 50
    wall_y_plus: 1
    orthogonal_wall_chords: 0.3
    far_field_follows_normals: 1   # evenly spaced far-field ends: CL 0.865, CD 0.0275
    wake_spacing_ratio: 1e4
    wake_aspect_ratio: 0           # the viscous wake's first cells as thin as the wall's
  flux: {plugin: hllew}
  viscous:
    turbulence: {plugin: baldwin_lomax}
  implicit_lines: wall_normal
  multigrid_levels: 3
  multigrid_start: 1500
  multigrid_cycle: V
  freeze_eddy_viscosity: 1500
  cfl_start: 1
  cfl: 1000
  cfl_ramp_iterations: 200
  steady_iterations: 6000
  residual_drop: 10
  loads:
    experiment_cp: ../share/experiments/rae2822_case9_cp_upper.dat   # drawn over plots/cp.png
time:
  dt: 0.05
  steps: 0
