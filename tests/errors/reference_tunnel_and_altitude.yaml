# The free stream's state given twice: an altitude (the ISA) and a tunnel's density.
# expect: {file}:7:18: error: reference.density_kg_m3: give either altitude_m (the ISA) or density_kg_m3 and temperature_k (a tunnel's static state), not both
case: error_case
reference:
  mach: 0.96
  altitude_m: 9000
  density_kg_m3: 0.06339
  temperature_k: 257.9
  alpha_deg: 0
  chord_m: 0.558698
  area_m2: 0.353147
  moment_point_m: [0.139675, 0, 0]
aerodynamics:
  model: quasi_steady
  cl_alpha_per_rad: 2.15
  cl_0: 0
structure:
  plugin: rigid_plunge
  mass_kg: 1950
time:
  dt: 0.05
  steps: 100
