# output.cp_range is [lowest, highest]: reversed or empty is refused at the key.
case: error_case
reference:
  mach: 0.8
  altitude_m: 0
  alpha_deg: 1.25
  chord_m: 1
  area_m2: 1
  moment_point_m: [0.25, 0, 0]
aerodynamics:
  model: quasi_steady
  cl_alpha_per_rad: 2.15
  cl_0: 0.1
time:
  dt: 0.05
  steps: 0
output:
  cp_range: [0.5, -1.5]
# expect: {file}:18:13: error: output.cp_range: expected [lowest, highest] with lowest < highest, found [0.5, -1.5]
