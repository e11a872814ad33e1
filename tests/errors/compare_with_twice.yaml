# A ladder of fidelity that names one model twice without labels (their histories would share a
# file).
# expect: {file}:23:12: error: compare_with[2].model: expected each label once (its history is history_quasi_steady.csv), found 'quasi_steady' again (it is compare_with[1]'s too; a model taken twice needs a label)
case: error_case
reference:
  mach: 0.9
  altitude_m: 9000
  alpha_deg: 2.14
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [6.05266, 0, 0]
aerodynamics:
  model: quasi_steady
  cl_alpha_per_rad: 2.15
  cl_0: 0.1
structure:
  plugin: rigid_plunge
  mass_kg: 1950
compare_with:
  - model: quasi_steady
    cl_alpha_per_rad: 2.0
    cl_0: 0.1
  - model: quasi_steady
    cl_alpha_per_rad: 2.3
    cl_0: 0.1
time:
  dt: 0.05
  steps: 100
