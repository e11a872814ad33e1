# One grid section serves every generator and reader: a key of another one is refused, naming
# what it is for and what this section has (issue 21: `gustwb check` printed the flat-plate and
# wing generators' keys under a NACA C-grid).
case: error_case
reference:
  mach: 0.8
  altitude_m: 0
  alpha_deg: 1.25
  chord_m: 1
  area_m2: 1
  moment_point_m: [0.25, 0, 0]
aerodynamics:
  model: cfd
  grid:
    generator: naca_c_grid
    points_around: 129
    cells_span: 8
    height_chords: 2
    length_unit: 0.5
time:
  dt: 0.05
  steps: 0
# expect: {file}:17:17: error: aerodynamics.grid.cells_span: applies only with generator wing_c_h; this section has generator "naca_c_grid"
# expect: {file}:18:20: error: aerodynamics.grid.height_chords: applies only with generator flat_plate; this section has generator "naca_c_grid"
# expect: {file}:19:18: error: aerodynamics.grid.length_unit: applies only with plot3d or cgns; this section has none of them
