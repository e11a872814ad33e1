# A time step that strides over the gust: 2 * 12.5 c (the 1-cos gust's length is twice its
# gradient distance) in steps of 10 c/V is 2.5 steps, so its peak falls between them. Before the
# check this ran to the end with dn = 0 and no word (issue 21); now `gustwb run` refuses it,
# placed at time.dt, with the dt that resolves the gust.
case: gust_between_steps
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
  start_chords: 3.0
time:
  dt: 10.0
  steps: 40
