# The SST stand-in's cruise at M 0.9, alpha 2.14 deg, 9000 m (sst_cruise_m09.yaml's case), with
# thin-layer Navier-Stokes and Baldwin-Lomax as the paper (Re = 2.353e7 on the 2.754 m chord),
# line-implicit LU-SGS, on a grid clustered to the wall for y+ 1 on the fine level (2 medium, 4
# coarse). The thin layer is the wing's: the block's wall-normal direction is the one whose wall
# cells are thinnest, and the body wrapped into the root plane, across it, keeps its no-slip
# wall without stress terms (as a thin-layer code has it).
#
#   gustwb run workflows/sst_cruise_m09_tlns.yaml
#
# The grid lines leave the wall along its normal for 0.05 c and end half-way towards where the
# normals point (with their ends evenly on the far field, the lines bent off the normals folded
# the medium level's cells at the crank). With straight wall lines the medium wing's CD over its
# Euler value was 0.0100, 2.7 times a turbulent flat plate's 0.0037; along the normals it is
# 0.0040 (docs/sst_results.md).
# The Euler cruise (sst_cruise_m09.yaml) is the documented cheaper start of the gust cases
# (docs/sst_results.md gives both).
case: sst_cruise_m09_tlns
reference:
  mach: 0.9
  altitude_m: 9000
  alpha_deg: 2.14
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [6.05266, 0, 0]
geometry:
  model: half
  wing:
    tip: flat
    stations:
      - {leading_edge_m: [4.200, 0, 0], chord_m: 4.245, thickness: 0.04}
      - {leading_edge_m: [4.94124, 0.33, 0], chord_m: 3.62391, thickness: 0.04}
      - {leading_edge_m: [6.895, 1.200, 0], chord_m: 1.9865, thickness: 0.03}
      - {leading_edge_m: [9.005, 2.360, 0], chord_m: 0.2987, thickness: 0.03}
  body:
    shape: sears_haack
    nose_m: [0, 0, 0]
    length_m: 11.5
    max_radius_m: 0.33
aerodynamics:
  model: cfd
  grid:
    generator: wing_c_h
    level: medium
    wall_y_plus: 1                 # the fine level's first cell (medium y+ 2, coarse 4)
    wake_spacing_ratio: 1000
    # The body's nose and tail lie in the C-grid's front and wake, where its cells grow towards
    # the far field: twice the default cells in the wake and 1.5 times wall to far field.
    cells_wake: 16
    cells_normal: 24
    orthogonal_wall_chords: 0.05
    far_field_follows_normals: 0.5
  flux:
    plugin: hllew
  viscous:
    turbulence: {plugin: baldwin_lomax}
  implicit_lines: wall_normal
  freeze_eddy_viscosity: 1500
  steady_iterations: 600
  multigrid_levels: 4
  residual_drop: 6
  cfl: 50
  loads:
    root_point_m: [5.84722, 0.33, 0]
    section_eta: [0.2, 0.3, 0.5, 0.7, 0.9]
time:
  dt: 0.05
  steps: 0
