# ONERA M6 wing, AGARD AR-138 run 2308 (M 0.8395, alpha 3.06 deg, Re 11.72e6 on the mean
# aerodynamic chord), thin-layer Navier-Stokes with Baldwin-Lomax (the paper's model), fully
# turbulent, LU-SGS implicit along the wall-normal lines, on the generated C-H grid (as
# onera_m6_euler.yaml, with the first cell from y+, twice the cells wall to far field and the
# lines leaving the wall along its normal). The reference altitude is the ISA one that gives the
# tunnel's Reynolds number.
#
#   gustwb run workflows/onera_m6_tlns.yaml
#
# Medium level (160 x 64 x 48 cells, 491520; 600 W-cycles, 10.5 minutes here): CL 0.2694,
# CD 0.01888; the upper surface's shock within 0.2-1.0 % chord of the measured one at eta
# 0.20-0.90, Cp within an RMS of 0.033-0.090 of the taps (Euler on its medium grid: 1.7-3.9 % and
# 0.105-0.129). With 32 cells wall to far field (the Euler grid's count) the cells off the wall
# at the leading edge were 0.005-0.05 c: the curl of the velocity there, a discretisation error
# of the strong irrotational gradient round the leading edge, made Baldwin-Lomax's F = y |omega|
# largest 0.03 c out, its eddy viscosity 8000 times the laminar one over the whole layer, and the
# suction peaks went (CL 0.241, CD 0.0313, shocks 9-14 % chord aft outboard). CI runs the coarse
# level for a few hundred cycles.
case: onera_m6_tlns
reference:
  mach: 0.8395
  altitude_m: 830.4               # the ISA altitude whose Re on the MAC is the tunnel's 11.72e6
  alpha_deg: 3.06
  chord_m: 0.64607                 # the experiment's mean aerodynamic chord
  area_m2: 1.51499                 # both halves of the CAD planform (0.757495 m^2 a side)
  moment_point_m: [0.16152, 0, 0]  # a quarter of the mean chord from the apex
geometry:
  model: half
  wing:
    tip: flat
    stations:
      - {leading_edge_m: [0, 0, 0], chord_m: 0.810491, section: table,
         section_file: ../share/airfoils/onera_m6.dat}
      - {leading_edge_m: [0.690670, 1.1963, 0], chord_m: 0.455914, section: table,
         section_file: ../share/airfoils/onera_m6.dat}   # leading edge swept 30.0 deg
aerodynamics:
  model: cfd
  grid:
    generator: wing_c_h
    level: medium
    wall_y_plus: 1                 # the fine level's first cell (medium y+ 2, coarse 4)
    wake_spacing_ratio: 1000
    cells_normal: 32               # at the coarse level: 64 wall to far field at the medium one
    orthogonal_wall_chords: 0.05
    far_field_follows_normals: 0.5 # at 0 the lines bent off the normals cross (the grid folds)
  flux:
    plugin: hllew
  viscous:
    turbulence: {plugin: baldwin_lomax}
  implicit_lines: wall_normal
  freeze_eddy_viscosity: 1500
  steady_iterations: 600           # W-cycles; the loads hold 4 digits after 200
  multigrid_levels: 4
  residual_drop: 6
  cfl: 50
  loads:
    section_eta: [0.20, 0.44, 0.65, 0.80, 0.90, 0.96, 0.99]
    experiment_cp: ../share/experiments/onera_m6_2308_cp.dat
time:
  dt: 0.05
  steps: 0
