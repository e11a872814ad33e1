# The SST stand-in's wing as an elastic plate (the paper's assumption 4, Fig. 2): its natural
# modes and one image a mode, for the flexible gust cases.
#
#   gustwb run workflows/sst_plate_modes.yaml
#
# The exposed wing, from the side of the body (y = 0.33 m) to the tip, clamped at the body; an
# aluminium two-skin plate (E 71 GPa, nu 0.33, skins 3 mm, density 2800 kg/m^3 times 1.63 for
# ribs, spars and systems), the skins at +-h/2 of the structural depth h = 4 (t/c) c xi (1 - xi).
# The first mode is the first bending at 16.05 Hz, f c / V = 0.162 at M 0.9 and 9000 m (the
# paper's structural response: 0.158, 15.7 Hz). The run has no steps: it writes modes.csv and
# images/mode_<i>_plate_<n>.png. Mesh convergence: docs/sst_plate_modes.md.
case: sst_plate_modes
reference:
  mach: 0.9
  altitude_m: 9000
  alpha_deg: 2.14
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
aerodynamics:
  model: quasi_steady
  cl_alpha_per_rad: 2.15
  cl_0: 0.10841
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
output:
  camera: top
time:
  dt: 0.05
  steps: 0
