# A misspelt plugin parameter: rejected with a suggestion and the list of keys.
# expect: {file}:21:3: error: gust.amplitud_m_s: unknown key; did you mean 'amplitude_m_s'? (gust plugin 'one_minus_cosine' takes: amplitude_m_s, gradient_chords, start_chords, sense, pulses, spacing_chords)
# expect: {file}:20:3: error: gust.amplitude_m_s: missing required key: a real number > 0 [m/s] (Design gust velocity W0 (Eq. 10); the peak of the profile), for gust plugin 'one_minus_cosine'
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
  amplitud_m_s: 15.24
  gradient_chords: 12.5
time:
  dt: 0.05
  steps: 100
