# NACA 0012 at M 0.8, alpha 1.25 deg, inviscid: the grid-convergence study of Vassberg and
# Jameson ("In Pursuit of Grid Convergence for Two-Dimensional Euler Solutions", J. Aircraft
# 47(4), 1152-1166, 2010; AIAA 2009-4114) on gustwb's C-grid family. Their section (the NACA
# 0012 equation extended to a sharp trailing edge at x = 1.0089304, reference chord 1), their far
# field (about 150 chords) with the point-vortex correction (far_field_vortex: auto is on in 2D),
# each level run to 12 orders. The levels are one key apart, a factor 2 in cells per direction:
#
#   gustwb run workflows/naca0012_grid_study.yaml --set aerodynamics.grid.refinement=R
#
# R = -1 (129 x 33 points), 0 (257 x 65), 1 (513 x 129), 2 (1025 x 257). The results, their
# Richardson extrapolation and the published continuum values are in
# share/verification/naca0012_grid_study.csv and docs/naca0012_grid_study.md; CI runs R = 0
# and 1 against that table (tests/CMakeLists.txt).
case: naca0012_grid_study
reference:
  mach: 0.8
  altitude_m: 0
  alpha_deg: 1.25
  chord_m: 1.0
  area_m2: 1.0
  moment_point_m: [0.25, 0, 0]   # quarter chord
aerodynamics:
  model: cfd
  grid:
    generator: naca_c_grid
    naca: "0012"
    trailing_edge: sharp
    refinement: 0
    points_around: 257
    points_normal: 65
    points_wake: 25
    far_field_chords: 150
    wake_aspect_ratio: 0           # the family as it was run (the cut's cells as thin as the wall's)
    wall_spacing_chords: 0.002     # over 2^R: about the cell length round the leading edge
  flux:
    plugin: hllew
  reconstruction: muscl3
  steady_iterations: 8000        # multigrid cycles, at most
  multigrid_levels: 4            # R + 4 on the finer levels (--set aerodynamics.multigrid_levels)
  multigrid_damping: 0.5         # at 0.7 the weak lower-surface shock holds the residual near 1e-2
  residual_drop: 12
time:
  dt: 0.05
  steps: 0
