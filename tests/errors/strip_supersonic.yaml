# The indicial strip model asked for at M 2: it is subsonic (its functions and their
# Prandtl-Glauert scaling are).
# expect: {file}:13:3: error: aerodynamics.compressibility: the indicial strip model is subsonic, the case is at M 2: use quasi_steady or cfd (aerodynamics plugin 'indicial_strip')
case: error_case
reference:
  mach: 2.0
  altitude_m: 15000
  alpha_deg: 2.0
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [6.05266, 0, 0]
aerodynamics:
  model: indicial_strip
  cl_alpha_per_rad: 2.15
  cl_0: 0.1
structure:
  plugin: rigid_plunge
  mass_kg: 1950
time:
  dt: 0.05
  steps: 100
