# A gust shorter than the cells about the section: a 1-cos pulse 0.6 c long (gradient 0.3 c) on
# a 65 x 17 C-grid whose cells within a chord of the wall are up to about a chord long along the
# stream. The time step resolves it (30 steps across), the grid does not: the cells sample the
# gust at their centres, so its peak is lost. `gustwb run` refuses it before the cruise, placed
# at the grid's generator (issue 21).
case: gust_shorter_than_cells
reference:
  mach: 0.5
  altitude_m: 9000
  alpha_deg: 0
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [0.6885, 0, 0]
aerodynamics:
  model: cfd
  grid:
    generator: naca_c_grid
    points_around: 65
    points_normal: 17
    points_wake: 9
    far_field_chords: 20
  steady_iterations: 10
structure:
  plugin: rigid_plunge
  mass_kg: 1950
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 15.24
  gradient_chords: 0.3
  start_chords: -2.0
time:
  dt: 0.02
  steps: 10
output:
  images: false
