# A misspelt gust plugin: the registered names and the folders searched.
# expect: {file}:19:11: error: gust.plugin: no gust plugin named 'one_minus_cosin'; did you mean 'one_minus_cosine'? Registered gust plugins: cs25_discrete, gust_file, harmonic, indicial_step, one_minus_cosine, sharp_edged, von_karman. Folders searched: 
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
  plugin: one_minus_cosin
  amplitude_m_s: 15.24
  gradient_chords: 12.5
time:
  dt: 0.05
  steps: 100
