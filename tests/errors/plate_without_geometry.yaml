# A plate over the wing of a workflow that has no geometry section.
# expect: {file}:19:13: error: structure.planform: wing needs the workflow's geometry section with a wing (structure plugin 'plate')
case: error_case
reference:
  mach: 0.9
  altitude_m: 9000
  alpha_deg: 2.14
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [6.05266, 0, 0]
aerodynamics:
  model: quasi_steady
  cl_alpha_per_rad: 2.15
  cl_0: 0.10841
structure:
  plugin: plate
  rigid: plunge
  mass_kg: 1950
  planform: wing
  law: solid
  youngs_modulus_pa: 71e9
  poisson_ratio: 0.33
  density_kg_m3: 2800
  depth: uniform
  depth_m: 0.01
  modes: 2
  damping_ratio: 0.02
gust:
  plugin: one_minus_cosine
  amplitude_m_s: 15.24
  gradient_chords: 12.5
time:
  dt: 0.05
  steps: 100
