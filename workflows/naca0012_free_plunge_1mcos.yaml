# A NACA 0012 section free in plunge with the mass ratio of the paper's SST (1950 kg on
# 10.12 m^2 of a 2.754 m chord at 9000 m: mu = m / (rho S c) = 150), at M 0.5, flying into the
# paper's one-minus-cosine gust (15.24 m/s, H = 12.5 chords, Eq. 10). Direct coupling (the flow
# solver and Eq. 6 subiterated together, Eqs. 2 and 6), then the quasi-steady model (Eqs. 7-8)
# and the indicial strip model (Wagner's and Kuessner's functions) on the same case, a ladder of
# fidelity: history.csv, history_quasi_steady.csv and history_indicial_strip.csv side by side,
# the log's last lines each model's peak against the flow solver's.
#
#   gustwb run workflows/naca0012_free_plunge_1mcos.yaml
#
# The models' lift slope is Prandtl-Glauert's, 2 pi / sqrt(1 - 0.5^2) = 7.255 /rad; the direct
# coupling has the lift lag the quasi-steady model leaves out and the strip model puts back.
case: naca0012_free_plunge_1mcos
reference:
  mach: 0.5
  altitude_m: 9000
  alpha_deg: 0
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [0.6885, 0, 0]   # quarter chord, 0.25 x 2.754 m
aerodynamics:
  model: cfd
  grid:
    generator: naca_c_grid
    points_around: 257
    points_normal: 65
    points_wake: 41
    far_field_chords: 50
  flux: {plugin: hllew}
  steady_iterations: 1000
  multigrid_levels: 4
  residual_drop: 6               # enough for a start (alpha 0 is slow past 7)
compare_with:
  - model: quasi_steady
    cl_alpha_per_rad: 7.255
    cl_0: 0.0
  - model: indicial_strip
    cl_alpha_per_rad: 7.255
    cl_0: 0.0
    leading_edge_x_m: 0.0          # the section's leading edge (the moment point is its quarter chord)
structure:
  plugin: rigid_plunge
  mass_kg: 1950
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 15.24
  gradient_chords: 12.5
  start_chords: -2.0
time:
  dt: 0.1
  steps: 400                       # 40 chords: the gust and the plunge response after it
  subiterations: 3                # W-cycles (the paper uses 3)
output:
  fields_every: 50              # VTK fields and pressure/deformation images (fields/, images/)
