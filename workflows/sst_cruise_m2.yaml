# The SST stand-in's wing in cruise at M 2, alpha 2 deg, 15000 m (the paper's supersonic
# case), steady Euler. The stand-in is the 3D issue's: a cranked arrow wing, leading edge swept
# 66 deg from the apex at x = 4.200 m to the crank at y = 1.200 m, then 61.2 deg to the tip at
# y = 2.360 m; one straight trailing edge swept 20 deg; chords 4.245 m (centreline), 1.9865 m
# (crank), 0.2987 m (tip); S = 10.129 m^2, MAC 2.7544 m; NACA 4-digit thickness, t/c 4 % at the
# side of the body (y = 0.33 m) falling linearly to 3 % at the crank and 3 % outboard; flat, no
# twist. NEXST-1's lines are not public; this matches what the paper and the press give.
#
# The Sears-Haack body (length 11.5 m, radius 0.33 m, R = R_max [4 xi (1 - xi)]^(3/4)) is in: the
# C-H grid's root plane is wrapped onto it (core/mesh/body_wrap.hpp) and the wing meets it at
# y = 0.27-0.33 m. The wing is flat, with no camber, twist or warp, unlike NEXST-1's; see the
# README for what the difference from the paper's CL0 = 0.112 (M 2, alpha 2 deg) explains. The
# wing's root bending and torsion are taken about the quarter chord of its section at the side
# of the body (y = 0.33 m); the loads are printed per component, wing and body.
#
# The reference quantities are the paper's (chord 2.754 m, area 10.12 m^2, the CG 6.05266 m from
# the nose as the moment point).
case: sst_cruise_m2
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
time:
  dt: 0.05
  steps: 0
