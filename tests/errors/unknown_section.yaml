# A misspelt top-level section.
# expect: {file}:24:1: error: times: unknown section; did you mean 'time'? (a workflow has: case, reference, geometry, aerodynamics, compare_with, structure, gust, time, output, plugins, sweep, parallel)
# expect: {file}:5:1: error: time.dt: missing required key: a real number > 0 [c/V] (Time step, nondimensional (chords flown))
# expect: {file}:5:1: error: time.steps: missing required key: an integer >= 0, <= 100000000 (Number of time steps (0: the cruise solution only))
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
times:
  dt: 0.05
  steps: 100
