# A sweep that finds where a damping crosses zero (the mechanism of a flutter sweep), on a case
# with a closed form: the quasi-steady SST free in plunge and pitch (Eqs. 7-8), whose short
# period's characteristic polynomial is s (s^2 + (p - d) s - (k + p d)), p = q S CL_alpha / (m V),
# d = (q S c / I) Cm_q c / (2V), k = (q S c / I) Cm_alpha: undamped at p = d, that is at
# Cm_q = 2 CL_alpha I_yy / (m c^2) = 3.0912 for the paper's m, I_yy, c and CL_alpha = 2.15. The
# 1-cos gust excites it; the damping of theta after the gust (t >= 60 c/V) is fitted in each
# case. tests/CMakeLists.txt checks the crossing the sweep reports (linear between the cases
# 2 and 4, where the closed form gives the damping ratios 0.017006 and -0.014207 (the sweep fits
# both to 6 digits), at 3.0897).
#
# Mass, inertia and centre of gravity are the paper's. The paper does not give the pitching
# moment derivatives: cm_alpha_per_rad = -1.2 (about the centre of gravity) is chosen so that
# the short-period frequency of this model, f c / V = 0.0119, matches the response frequency
# the paper reports for plunge and pitch (0.012); cm_q_per_rad = -2 is an assumed pitch damping.
case: sweep_pitch_damping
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
  steps: 8000
  subiterations: 3
output:
  images: false
sweep:
  key: aerodynamics.cm_q_per_rad
  values: [-2, 0, 2, 4, 6]
  monitor: "dn [g]"
  damping_column: "theta [deg]"
  damping_from_chords: 60
