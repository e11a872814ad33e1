# A gust-gradient sweep: the NAL SST experimental airplane, rigid, free in plunge and pitch, in
# one-minus-cosine gusts of gradient H = 3.3 to 39 chords (9 to 107 m, CS-25.341(a)'s range) at
# the paper's W0 = 15.24 m/s, quasi-steady: each case into RUN_DIR/case_<n>/, the peak load
# factor of each in RUN_DIR/sweep.csv and plots/sweep_peak.png, the critical gradient named in
# the log. (The design gust velocity's H^(1/6) law and the search between the values are the
# certification-loads issue's; here the amplitude is the paper's at every H.)
#
#   gustwb run workflows/sst_quasi_steady_gust_sweep.yaml
#
# Mass, inertia and centre of gravity are the paper's. The paper does not give the pitching
# moment derivatives: cm_alpha_per_rad = -1.2 (about the centre of gravity) is chosen so that
# the short-period frequency of this model, f c / V = 0.0119, matches the response frequency
# the paper reports for plunge and pitch (0.012); cm_q_per_rad = -2 is an assumed pitch damping.
case: sst_quasi_steady_gust_sweep
reference:
  mach: 0.9
  altitude_m: 9000
  alpha_deg: 2.14
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [6.05266, 0, 0]   # the centre of gravity
aerodynamics:
  model: quasi_steady
  cl_alpha_per_rad: 2.15
  cl_0: 0.10841
  cm_alpha_per_rad: -1.2
  cm_q_per_rad: -2.0
structure:
  plugin: rigid_plunge_pitch
  mass_kg: 1950
  iyy_kg_m2: 10632
  cg_m: [6.05266, 0, 0]
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 15.24
  gradient_chords: 12.5
  start_chords: -2.0
time:
  dt: 0.05
  steps: 4000
  subiterations: 3
output:
  images: true
sweep:
  key: gust.gradient_chords
  values: [3.27, 6, 9, 12.5, 18, 25, 38.85]
  monitor: "dn [g]"
