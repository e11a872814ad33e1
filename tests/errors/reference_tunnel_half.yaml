# A tunnel's static state needs its temperature as well as its density.
# expect: {file}:5:3: error: reference.temperature_k: missing required key: a tunnel's static state needs both density_kg_m3 and temperature_k; temperature_k is missing
case: error_case
reference:
  mach: 0.96
  density_kg_m3: 0.06339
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
