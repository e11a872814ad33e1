# No threads: parallel.threads must be at least 1.
# expect: {file}:26:12: error: parallel.threads: 0 violates 'threads >= 1, <= 256': expected an integer >= 1, <= 256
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
  steps: 100
parallel:
  threads: 0
