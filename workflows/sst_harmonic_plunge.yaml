# The paper's Fig. 5: the SST stand-in, rigid, free in plunge, in the harmonic vertical
# perturbation of Eq. 9 (w0 = 15.24 m/s, k = omega c / V = pi / 12.5) at M 0.9, alpha 2.14 deg,
# 9000 m: direct coupling (the flow solver and Eq. 5 subiterated together) and the quasi-steady
# model (Eqs. 7-8) twice in one run directory, with the lift slope of this grid's cruise and with
# the paper's 2.15: history.csv, history_quasi_steady.csv, history_quasi_steady_paper.csv, and
# the plots of z, alpha (the motion's dalpha = zdot / V with the cruise's 2.14 deg) and dn
# overlaid.
#
#   gustwb run workflows/sst_harmonic_plunge.yaml
#
# Run time on this 2-core machine (one core): about 15 minutes on the medium grid (the cruise 4,
# the 500 steps 11); CI runs the coarse grid for 10 c/V.
#
# The stand-in is the 3D issue's (sst_cruise_m09.yaml says what it is and how it differs from
# NEXST-1): Euler, HLLEW, the medium C-H grid (442368 cells). Mass, inertia and centre of gravity
# are the paper's. The gust's front starts 3 chords ahead of the centre of gravity (x = -2.21 m,
# ahead of the nose); p = 3 subiterations (the paper's). docs/sst_results.md sets this run
# beside the paper's figures and the other cases.
#
# The compared quasi-steady model's slopes are this medium grid's cruise, central differences of
# sst_cruise_m09.yaml at alpha 1.64 and 2.64 deg: CL 0.082156 and 0.137381, CL_alpha = 3.1641
# /rad; Cm about the centre of gravity -0.037321 and -0.064176, Cm_alpha = -1.5387 /rad (the
# one-sided slopes below and above 2.14 deg differ by 7 %: the transonic flow's). cl_0 is the
# cruise's CL at 2.14 deg, 0.10884 (the weight needs 0.1084).
case: sst_harmonic_plunge
reference:
  mach: 0.9
  altitude_m: 9000
  alpha_deg: 2.14
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [6.05266, 0, 0]   # the centre of gravity
geometry:
  model: half
  wing:
    tip: flat
    stations:
      - {leading_edge_m: [4.200, 0, 0], chord_m: 4.245, thickness: 0.04}
      - {leading_edge_m: [4.94124, 0.33, 0], chord_m: 3.62391, thickness: 0.04}
      - {leading_edge_m: [6.895, 1.200, 0], chord_m: 1.9865, thickness: 0.03}
      - {leading_edge_m: [9.005, 2.360, 0], chord_m: 0.2987, thickness: 0.03}
  body:
    shape: sears_haack
    nose_m: [0, 0, 0]
    length_m: 11.5
    max_radius_m: 0.33
aerodynamics:
  model: cfd
  grid:
    generator: wing_c_h
    level: medium
    wall_spacing_chords: 0.0005
    cells_wake: 16
    cells_normal: 24
  flux:
    plugin: hllew
  steady_iterations: 600
  multigrid_levels: 4
  residual_drop: 6
  cfl: 50
  loads:
    root_point_m: [5.84722, 0.33, 0]   # the quarter chord of the wing's section at the body's side
    section_eta: [0.2, 0.3, 0.5, 0.7, 0.9]
structure:
  plugin: rigid_plunge
  mass_kg: 1950
compare_with:
  - model: quasi_steady
    cl_alpha_per_rad: 3.1641   # CL_alpha of this grid's cruise (see the header)
    cl_0: 0.10884
  - model: quasi_steady
    label: quasi_steady_paper
    cl_alpha_per_rad: 2.15   # the paper's CL_alpha
    cl_0: 0.10884
gust:
  plugin: harmonic
  amplitude_m_s: 15.24       # 50 ft/s
  reduced_frequency: 0.25132741228718345   # pi / 12.5
  start_chords: -3.0
time:
  dt: 0.5
  steps: 500                # 250 chords: ten periods of the perturbation, 50 steps each
  subiterations: 3
output:
  fields_every: 100
