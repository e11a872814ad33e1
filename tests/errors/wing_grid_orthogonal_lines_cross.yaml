# Wall lines that leave along the normals and end evenly on the far field cross near the leading
# edge once there are enough cells wall to far field (64 here): refused at the key, with the way
# out, not by the flow solver.
case: error_case
reference:
  mach: 0.84
  altitude_m: 0
  alpha_deg: 3
  chord_m: 0.646
  area_m2: 1.5
  moment_point_m: [0.16, 0, 0]
geometry:
  model: half
  wing:
    stations:
      - {leading_edge_m: [0, 0, 0], chord_m: 0.81, section: naca4, thickness: 0.1}
      - {leading_edge_m: [0.69, 1.2, 0], chord_m: 0.46, section: naca4, thickness: 0.1}
aerodynamics:
  model: cfd
  grid:
    generator: wing_c_h
    level: coarse
    cells_normal: 64
    wall_spacing_chords: 0.00001
    orthogonal_wall_chords: 0.05
time:
  dt: 0.05
  steps: 0
# expect: {file}:25:29: error: aerodynamics.grid.orthogonal_wall_chords: grid block 'wing': cell (37, 26, 17) has volume -1.892e-08 c^3: the grid is folded or left-handed there (i, j, k 1-based); lines that leave the wall along its normals cross when they end evenly on the far field: set far_field_follows_normals to 0.5 or more (or orthogonal_wall_chords to 0) (aerodynamics plugin 'cfd')
