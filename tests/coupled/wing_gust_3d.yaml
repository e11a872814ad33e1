# A 3D coupled run: the ONERA M6 planform (NACA thickness) free in plunge, flying into a 1-cos
# gust, 10 steps on the coarse C-H grid: the direct coupling of Eqs. 2 and 6 in 3D, and the
# root bending and torsion columns of history.csv, and those of a monitor station at mid-span
# (tests/CMakeLists.txt checks both).
case: wing_gust_3d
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
  loads: {monitor_eta: [0.5]}       # the bending and torsion at mid-span, each step
structure:
  plugin: rigid_plunge
  mass_kg: 100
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
