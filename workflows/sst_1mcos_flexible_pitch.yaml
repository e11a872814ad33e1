# The paper's fourth and most complete gust case: the SST stand-in, flexible, free in plunge and
# pitch about its centre of gravity, flies through the one-minus-cosine gust (Eq. 10: W0 = 15.24
# m/s, H = 12.5 c) at M 0.9, alpha 2.14 deg, 9000 m, by direct coupling: the flow solver, Eq. 5's
# rigid motions and the plate's six elastic modes (Eq. 6; sst_plate_modes.yaml,
# docs/sst_plate_modes.md: f1 = 16.05 Hz, f c / V = 0.162 against the paper's 0.158)
# subiterated together, the volume grid deformed by the modes every subiteration. The paper's
# Figs. 7 (CL, CD, Cm, root bending), 8 (plunge, pitch) and 9 (q1 ... q6: here q3 ... q8, after
# plunge and pitch) are this run's plots.
#
#   gustwb run workflows/sst_1mcos_flexible_pitch.yaml
#
# Run time on this 2-core machine (one core): about 22 minutes on the medium grid (the cruise 4,
# the 800 steps 18); CI runs the coarse grid for 10 c/V.
#
# The stand-in is the 3D issue's (sst_cruise_m09.yaml says what it is and how it differs from
# NEXST-1): Euler, HLLEW, the medium C-H grid (442368 cells). Mass, inertia and centre of gravity
# are the paper's. The gust's front starts 3 chords ahead of the centre of gravity (x = -2.21 m,
# ahead of the nose); p = 3 subiterations (the paper's). docs/sst_results.md sets this run
# beside the paper's figures and the other cases.
case: sst_1mcos_flexible_pitch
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
  plugin: plate
  rigid: plunge_pitch
  mass_kg: 1950
  iyy_kg_m2: 10632
  cg_m: [6.05266, 0, 0]
  planform: wing
  root_y_m: 0.33
  law: two_skin
  youngs_modulus_pa: 71e9
  poisson_ratio: 0.33
  density_kg_m3: 2800
  mass_factor: 1.63
  skin_thickness_m: 0.003
  depth: parabolic
  modes: 6
  damping_ratio: 0.02
  chordwise_elements: 24
  spanwise_elements: 48
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 15.24       # 50 ft/s
  gradient_chords: 12.5
  start_chords: -3.0
time:
  dt: 0.25
  steps: 800                # 200 chords flown; 25 steps a period of the first bending mode
  subiterations: 3
output:
  fields_every: 100
