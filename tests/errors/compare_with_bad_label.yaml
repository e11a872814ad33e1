# A compare_with label that cannot name a file (its history is history_<label>.csv), and two
# entries of one label.
# expect: {file}:22:12: error: compare_with[1].label: expected a name of letters, digits, '_', '-' and '.' (its history is history_<label>.csv), found 'slope/2'
# expect: {file}:30:12: error: compare_with[3].label: expected each label once (its history is history_paper.csv), found 'paper' again (it is compare_with[2]'s too; a model taken twice needs a label)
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
    label: slope/2
    cl_alpha_per_rad: 2.0
    cl_0: 0.1
  - model: quasi_steady
    label: paper
    cl_alpha_per_rad: 2.3
    cl_0: 0.1
  - model: indicial_strip
    label: paper
    cl_alpha_per_rad: 2.3
    cl_0: 0.1
time:
  dt: 0.05
  steps: 100
