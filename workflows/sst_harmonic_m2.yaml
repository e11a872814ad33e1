# The harmonic perturbation of Eq. 9 (w0 = 15.24 m/s, k = pi / 12.5) at the design cruise, M 2,
# alpha 2 deg, 15000 m, on the SST stand-in, rigid, free in plunge: direct coupling against the
# quasi-steady model with the M 2 cruise's lift slope and with the paper's 2.15 (from its lift
# curve). The paper: "nearly no difference for the quasi-steady model and the
# direct-coupling method" at M 2; docs/sst_results.md says by how much they differ.
#
#   gustwb run workflows/sst_harmonic_m2.yaml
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
# The compared quasi-steady model's lift slope is this medium grid's M 2 cruise, a central
# difference of sst_cruise_m2.yaml at alpha 1.5 and 2.5 deg: CL 0.051824 and 0.086202, CL_alpha
# = 1.9697 /rad (8 % below the paper's 2.15); cl_0 is the cruise's CL at 2 deg, 0.06903.
case: sst_harmonic_m2
reference:
  mach: 2.0
  altitude_m: 15000
  alpha_deg: 2.0
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [6.05266, 0, 0]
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
    # The body's nose and tail lie in the C-grid's front and wake, where its cells grow towards
    # the far field: twice the default cells in the wake and 1.5 times wall to far field.
    cells_wake: 16
    cells_normal: 24
  flux:
    plugin: hllew
  steady_iterations: 600
  multigrid_levels: 4
  residual_drop: 6
  cfl: 50
  loads:
    root_point_m: [5.84722, 0.33, 0]
    section_eta: [0.2, 0.3, 0.5, 0.7, 0.9]
structure:
  plugin: rigid_plunge
  mass_kg: 1950
compare_with:
  - model: quasi_steady
    cl_alpha_per_rad: 1.9697   # CL_alpha of this grid's cruise (see the header)
    cl_0: 0.06903
  - model: quasi_steady
    label: quasi_steady_paper
    cl_alpha_per_rad: 2.15   # the paper's CL_alpha
    cl_0: 0.06903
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
