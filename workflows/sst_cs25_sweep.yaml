# A gust-gradient sweep as CS-25.341(a) asks for it: the NAL SST experimental airplane, rigid,
# free in plunge and pitch, quasi-steady, in the regulation's discrete gusts (cs25_discrete: the
# design gust velocity U_ref F_g (H / 107 m)^(1/6) at 9000 m and V_C, made true at the case's
# density) of gradient H = 9 to 107 m: each case into RUN_DIR/case_<n>/, the peak load factor
# and pitching moment of each in RUN_DIR/sweep.csv and plots/sweep_peak.png (sweep_peak_Cm.png),
# each load's critical gradient named in the log (CS-25.341(a)(3): the critical response for each
# load quantity). The weights and Z_mo are the paper's mass (1950 kg) with an assumed MTOW
# 2000 kg, MZFW 1900 kg and Z_mo 15000 m (F_g 0.952 at 9000 m). After the scan, nine
# golden-section cases bracket dn's critical gradient between the scan's neighbours of its
# largest peak to 0.8 % of it (79.57-80.22 m: 16 cases a sense, where a grid as fine as the
# bracket, 0.65 m, over 9-107 m would take 153), then nine more Cm's, from every case before
# (78.75-78.78 m: the pitching moment's critical gust is 1.5 % shorter than the load factor's);
# 50 cases in about a minute. Then the indicial strip model (Wagner's and Kuessner's lift lag,
# Prandtl-Glauert's time at M 0.9) confirms the critical case and the scan's values either side of it (RUN_DIR/confirm_<n>/ and
# confirm.csv: its peaks against the search's, a ladder of fidelity). Both senses of the gust
# are scanned and searched (sweep.also); the quasi-steady model is linear, so the down gust's
# |dn| is the up gust's, case for case.
#
#   gustwb run workflows/sst_cs25_sweep.yaml
#
# Mass, inertia and centre of gravity are the paper's. The paper does not give the pitching
# moment derivatives: cm_alpha_per_rad = -1.2 (about the centre of gravity) is chosen so that
# the short-period frequency of this model, f c / V = 0.0119, matches the response frequency
# the paper reports for plunge and pitch (0.012); cm_q_per_rad = -2 is an assumed pitch damping.
case: sst_cs25_sweep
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
  plugin: cs25_discrete
  gradient_m: 107
  speed: vc
  z_mo_m: 15000
  mtow_kg: 2000
  mlw_kg: 1950
  mzfw_kg: 1900
  start_chords: -2.0
time:
  dt: 0.05
  steps: 4000
  subiterations: 3
output:
  images: true
sweep:
  key: gust.gradient_m
  values: [9, 18, 30, 45, 60, 80, 107]
  monitor: ["dn [g]", "Cm"]         # each its peak and its own search; dn's is confirmed
  refine_cases: 9
  also:                             # both senses of the gust, each scanned and searched
    gust.sense: [up, down]
  confirm_with:
    - model: indicial_strip
      cl_alpha_per_rad: 2.15
      cl_0: 0.10841
      cm_alpha_per_rad: -1.2
      cm_q_per_rad: -2.0
