# A sweep's monitors: a list of history columns, each once.
# expect: {file}:29:23: error: sweep.monitor: expected a history column's name, found a mapping
# expect: {file}:29:31: error: sweep.monitor: expected each column once, found 'dn [g]' twice
case: sweep_monitor_bad
reference:
  mach: 0.5
  altitude_m: 0
  alpha_deg: 0
  chord_m: 1
  area_m2: 1
  moment_point_m: [0.25, 0, 0]
aerodynamics:
  model: quasi_steady
  cl_alpha_per_rad: 6.28
  cl_0: 0.0
structure:
  plugin: rigid_plunge
  mass_kg: 100
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 1
  gradient_chords: 5
time:
  dt: 0.1
  steps: 10
sweep:
  key: gust.gradient_chords
  values: [5, 10]
  monitor: ["dn [g]", {a: b}, "dn [g]"]
