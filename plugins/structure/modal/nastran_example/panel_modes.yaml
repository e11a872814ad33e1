# The modal plugin reading Nastran: the example panel of ../example_modes.txt (x 5..8 m, y 0..4
# m; bending 5 Hz, M 120 kg m^2; torsion 12 Hz, M 45 kg m^2) as a SOL 103 result in mm and t:
# panel.pch (the punch file's eigenvectors), panel.bdf (GRID cards), panel.f06 (the REAL
# EIGENVALUES table, generalized masses 1.2e5 and 4.5e4 t mm^2). The run writes modes.csv,
# which must give the gustwb mode file's frequencies and masses.
#
#   gustwb run plugins/structure/modal/nastran_example/panel_modes.yaml
case: nastran_panel_modes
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
  mode_file: panel.pch
  bulk_data_file: panel.bdf
  f06_file: panel.f06
  length_unit_m: 0.001
  mass_unit_kg: 1000
  damping_ratio: 0.02
time:
  dt: 0.05
  steps: 0
