# Plunge and pitch plus the first four modes of a rectangular wing panel, x 5..8 m, y 0..4 m
# (half span), as a solid aluminium plate 30 mm deep clamped at y = 0.
structure:
  plugin: plate
  rigid: plunge_pitch
  mass_kg: 1950
  iyy_kg_m2: 10632
  cg_m: [6.05266, 0, 0]
  planform: rectangle
  rectangle_m: [5, 0, 3, 4]
  law: solid
  youngs_modulus_pa: 71e9
  poisson_ratio: 0.33
  density_kg_m3: 2800
  depth: uniform
  depth_m: 0.03
  modes: 4
  damping_ratio: 0.02
  chordwise_elements: 6
  spanwise_elements: 8
