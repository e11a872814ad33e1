# A CS-25.341(a) gust-gradient sweep on the 2D section with the ladder of fidelity: a NACA 0012
# section free in plunge with the SST's mass ratio (the case of naca0012_free_plunge_1mcos, M 0.5
# at 9000 m) in the regulation's discrete gusts of H = 9 to 107 m (cs25_discrete, U_ds at V_C,
# the weights and Z_mo of sst_cs25_sweep). The quasi-steady model searches (seven gradients, then
# four golden-section cases about the largest peak); the indicial strip model and the flow solver
# (a coarse 129 x 33 C-grid) confirm the critical gradient and the scan's values either side of
# it: RUN_DIR/confirm.csv puts their peaks beside the search's. About a minute.
#
#   gustwb run workflows/naca0012_cs25_sweep.yaml
#
# The lift slope of both models is Prandtl-Glauert's, 2 pi / sqrt(1 - 0.5^2) = 7.255 /rad.
case: naca0012_cs25_sweep
reference:
  mach: 0.5
  altitude_m: 9000
  alpha_deg: 0
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [0.6885, 0, 0]
aerodynamics:
  model: quasi_steady
  cl_alpha_per_rad: 7.255
  cl_0: 0.0
structure:
  plugin: rigid_plunge
  mass_kg: 1950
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
  dt: 0.2
  steps: 450
  subiterations: 3
sweep:
  key: gust.gradient_m
  values: [9, 18, 30, 45, 60, 80, 107]
  monitor: "dn [g]"
  refine_cases: 4
  confirm_with:
    - model: indicial_strip
      cl_alpha_per_rad: 7.255
      cl_0: 0.0
      leading_edge_x_m: 0.0
    - model: cfd
      grid: {generator: naca_c_grid, points_around: 129, points_normal: 33, points_wake: 21, far_field_chords: 30}
      flux: {plugin: hllew}
      steady_iterations: 600
      multigrid_levels: 3
      residual_drop: 6
