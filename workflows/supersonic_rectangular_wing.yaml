# A rectangular wing at M 2 against exact linear theory: chord 1 m, span 2 m (aspect ratio A = 2,
# the half wing from its symmetry plane), 1 % biconvex section, alpha 0.5 deg, Euler.
#
# Linear theory, exact for a flat rectangular wing with beta A >= 1 (each tip's Mach cone stays
# clear of the other tip): ahead of the tips' Mach cones the loading is the 2D (Ackeret) one,
# Delta Cp = 4 alpha / beta, beta = sqrt(M^2 - 1); inside each cone it falls to half that on
# average, and each cone covers c^2 / (2 beta) of the wing, so
#
#   CL_alpha = (4 / beta) (1 - 1 / (2 beta A))   (R. T. Jones and D. Cohen, High Speed Wing
#                                                 Theory, Princeton 1960, sec. 8; Ashley and
#                                                 Landahl, Aerodynamics of Wings and Bodies, 1965)
#
# At M 2: beta = 1.7321, beta A = 3.464, CL_alpha = 2.3094 x 0.8557 = 1.9761 per rad, so
# CL = 0.017245 at 0.5 deg (the section is symmetric: CL(0) = 0; thickness adds no lift in linear
# theory). Both halves' area is the reference: area_m2 = 2.
#
# Thin and at a small angle because the theory is the limit of both: CL / alpha at 1 deg is 0.2 %
# above that at 0.5 deg, and a 3 % section's tip region carries more lift than the theory's, by an
# amount that the finer grids resolve (CL +1.65 / +1.68 / +2.22 % coarse / medium / fine at 0.5
# deg), where the 1 % section's excess falls with refinement (+1.48 / +1.17 / +1.04 %):
# docs/supersonic_wing.md.
case: supersonic_rectangular_wing
reference:
  mach: 2.0
  altitude_m: 15000
  alpha_deg: 0.5
  chord_m: 1.0
  area_m2: 2.0
  moment_point_m: [0.5, 0, 0]
geometry:
  model: half
  wing:
    tip: flat
    stations:
      - {leading_edge_m: [0, 0, 0], chord_m: 1.0, section: biconvex, thickness: 0.01}
      - {leading_edge_m: [0, 1, 0], chord_m: 1.0, section: biconvex, thickness: 0.01}
aerodynamics:
  model: cfd
  grid:
    generator: wing_c_h
    level: medium
    wall_spacing_chords: 0.0025
  flux:
    plugin: hllew
  steady_iterations: 400
  multigrid_levels: 3
  residual_drop: 8
  cfl: 20
  loads:
    section_eta: [0.25, 0.5, 0.75, 0.9]
time:
  dt: 0.05
  steps: 0
