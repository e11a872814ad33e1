# No aerodynamics section at all (structure and gust may be left out: fixed aircraft, still air).
# expect: {file}:3:1: error: aerodynamics: missing required section (model: one of cfd, indicial_strip, quasi_steady)
case: error_case
reference:
  mach: 0.9
  altitude_m: 9000
  alpha_deg: 2.14
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [6.05266, 0, 0]
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 15.24
  gradient_chords: 12.5
time:
  dt: 0.05
  steps: 100
