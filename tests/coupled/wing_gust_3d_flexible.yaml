# The flexible twin of wing_gust_3d.yaml: the ONERA M6 planform free in plunge and elastic, its
# wing an aluminium two-skin plate clamped at the root (the plate plugin's first four modes), in
# the 1-cos gust, 10 steps on the coarse C-H grid: Eqs. 2 and 6 in 3D with the volume grid
# deformed by the plate's modes every subiteration (tests/CMakeLists.txt checks that the modes
# respond and the run against the rigid one's).
case: wing_gust_3d_flexible
reference:
  mach: 0.8395
  altitude_m: 0
  alpha_deg: 3.06
  chord_m: 0.64607
  area_m2: 1.51499
  moment_point_m: [0.16152, 0, 0]
geometry:
  model: half
  wing:
    stations:
      - {leading_edge_m: [0, 0, 0], chord_m: 0.810491, thickness: 0.098}
      - {leading_edge_m: [0.690670, 1.1963, 0], chord_m: 0.455914, thickness: 0.098}
aerodynamics:
  model: cfd
  grid: {generator: wing_c_h, level: coarse}
  steady_iterations: 200
  multigrid_levels: 3
  residual_drop: 4
  cfl: 50
structure:
  plugin: plate
  rigid: plunge
  mass_kg: 100
  planform: wing
  law: two_skin
  youngs_modulus_pa: 71e9
  poisson_ratio: 0.33
  density_kg_m3: 2800
  mass_factor: 1.63
  skin_thickness_m: 0.0015
  depth: parabolic
  modes: 4
  damping_ratio: 0.02
  chordwise_elements: 12
  spanwise_elements: 24
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 15.24
  gradient_chords: 4
  start_chords: -0.5
time:
  dt: 0.2
  steps: 10
  subiterations: 3
output:
  images: false
