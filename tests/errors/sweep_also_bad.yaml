# A sweep's further dimensions given wrong: a value that is not a list, and a key of the sweep.
# expect: {file}:31:17: error: sweep.also.gust.sense: expected a list of at least one value, found 'down'
# expect: {file}:32:5: error: sweep.also.sweep.monitor: expected a key of the case (gust.sense, reference.altitude_m, ...), found 'sweep.monitor'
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
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 15.24
  gradient_chords: 12.5
time:
  dt: 0.05
  steps: 100
sweep:
  key: gust.gradient_chords
  values: [5, 10]
  monitor: "dn [g]"
  also:
    gust.sense: down
    sweep.monitor: [x]
