# A run that would write more than gustwb lets one write: 1e8 steps with a history row every
# step (1e8 rows, some 30 GB of history.csv). Refused when the workflow is read, at the key that
# decides it, with the smallest value that fits.
# expect: {file}:28:18: error: output.history_every: time.steps = 100000000 with a row every 1 steps makes 100000000 rows of history.csv; at most 10000000: give history_every >= 10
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
  cl_0: 0.10841
structure:
  plugin: rigid_plunge
  mass_kg: 1950
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 15.24
  gradient_chords: 12.5
time:
  dt: 0.05
  steps: 100000000
output:
  history_every: 1
