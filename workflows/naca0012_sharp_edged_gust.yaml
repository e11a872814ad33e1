# NACA 0012 at M 0.5, alpha 0, held fixed, flying into a sharp-edged gust (field-velocity
# method): the lift builds up as the gust front sweeps over the section, as Kuessner's function
# describes it in incompressible flow (slower at M 0.5). The gust, 1 m/s at V = 170 m/s, is a
# 0.34 deg step in angle of attack: small enough for a linear response. Its front is half a
# chord ahead of the quarter chord at t = 0, so it reaches the leading edge at t = 0.25 c/V.
#
#   gustwb run workflows/naca0012_sharp_edged_gust.yaml
#
# history.csv has CL(t), rising towards gustwb's own steady lift at the gust's angle (0.336737
# deg): CL 0.0475, a steady run of this workflow with --set reference.alpha_deg=0.336737 --set
# time.steps=0 (224 cycles, 6 orders; the generator's grid of issue 20, far-field line ends along
# the wall normals), a slope of 8.08 per rad for the 12 % section at M 0.5. At t = 15 c/V (the
# last step) CL is 0.04389, 92 % of it (CI holds 0.04388-0.04390). The flat plate's
# 2 pi / sqrt(1 - M^2) x 0.00588 rad = 0.0427 is not the limit: the run passes it at t = 11.8 c/V.
# The indicial reference flies the same gust (compare_with: Kuessner's function, time scaled by
# beta^2 = 0.75, tending to the same 0.0475) and is drawn over gustwb's CL in plots/CL.png: it
# gives 0.0196, 0.0381 and 0.0462 at t = 1, 5 and 15 c/V where gustwb gives 0.0178, 0.0358 and
# 0.0439 (9, 6 and 5 % below; CI holds the reference's 0.04616 at the last step): the compressible
# section's lift builds more slowly than the Prandtl-Glauert-scaled incompressible function says.
# The far field's point vortex is held at the cruise's circulation (zero at alpha 0) through the
# gust: the circulation the gust adds is shed into the wake, inside the far field.
# subiterations.csv has each step's convergence.
case: naca0012_sharp_edged_gust
reference:
  mach: 0.5
  altitude_m: 0
  alpha_deg: 0
  chord_m: 1.0
  area_m2: 1.0
  moment_point_m: [0.25, 0, 0]   # quarter chord
aerodynamics:
  model: cfd
  grid:
    generator: naca_c_grid
    points_around: 257
    points_normal: 65
    points_wake: 41
    far_field_chords: 50
  flux: {plugin: hllew}
  steady_iterations: 1000        # multigrid cycles of the cruise
  multigrid_levels: 4            # also in the subiterations (dual time)
  residual_drop: 6               # enough for a start (alpha 0 is slow past 7)
gust:
  plugin: sharp_edged
  amplitude_m_s: 1.0
  start_chords: -0.5
compare_with:                    # the indicial reference: Kuessner's function (plots/CL.png)
  - model: indicial_strip
    cl_alpha_per_rad: 8.08         # gustwb's own steady slope at M 0.5 (above)
    cl_0: 0.0
    leading_edge_x_m: 0.0          # the gust front reaches the leading edge at t = 0.25 c/V
time:
  dt: 0.05                       # 20 steps a chord: the front crosses the section in 20
  steps: 300                     # 15 chords flown
  subiterations: 3                # W-cycles (the paper uses 3)
output:
  fields_every: 30              # VTK fields and pressure/deformation images (fields/, images/)
