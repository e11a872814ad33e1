# A Nastran punch file read without the bulk data that places its grids.
# expect: {file}:16:3: error: structure.bulk_data_file: missing required key with format: nastran (structure plugin 'modal')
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
  plugin: modal
  rigid: plunge
  mass_kg: 1950
  format: nastran
  mode_file: ../../plugins/structure/modal/nastran_example/panel.pch
  damping_ratio: 0.02
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 15.24
  gradient_chords: 12.5
time:
  dt: 0.05
  steps: 100
