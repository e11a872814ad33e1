# Flutter of the AGARD 445.6 wing, weakened model 3, at M 0.96 (Yates, AGARD R-765 / NASA
# TM-100492, tested in air in NASA Langley's Transonic Dynamics Tunnel): a sweep over the tunnel's
# density at its Mach number and temperature, each case the wing free in its first four plate
# modes, excited by a 1-cos gust and fitted (matrix pencil) for its least damped mode; the
# flutter point is where that damping crosses zero, reported as the speed index
# V / (b_s omega_alpha sqrt(mu)) and omega / omega_alpha.
#
#   gustwb run workflows/agard445_flutter_m096.yaml
#
# writes sweep.csv (a row a case: frequency, damping ratio, speed index, mass ratio),
# plots/sweep_damping.png and plots/sweep_frequency.png against the speed index, and the flutter
# point in the log. The measured point at M 0.960: speed index 0.3076, omega / omega_alpha 0.3648
# at rho 0.06339 kg/m^3, V 309.0 m/s, mu 225.82 (Yates' Table; 0.3059 and 0.3807 at M 0.954:
# --set reference.mach=0.954 --set reference.temperature_k=258.3). docs/agard445_flutter.md has
# the results, the plate's tuning, the boundary against Mach number and the time-step,
# subiteration and grid studies. Coarse, as shipped: 0.3318 and 0.3793 (+7.9 %, +4.0 %).
#
# Level coarse (30720 cells, four cases of 300 steps: about 2 minutes on one core of this
# machine) is the default and what CI runs; --set aerodynamics.grid.level=medium (245760) is the
# grid study's second level.
#
# The wing: root chord 1.833 ft, tip chord 1.208 ft, semispan 2.5 ft, quarter-chord sweep 45 deg
# (leading edge 46.7 deg), NACA 65A004 streamwise (share/airfoils/naca65a004.dat), mounted on the
# tunnel wall: a half model whose symmetry plane is the wall (inviscid). The structure: a solid
# plate of the planform, depth 4 (t/c) c xi (1 - xi) (the section's 4 % at mid-chord), clamped at
# the root, orthotropic with the fibres along the mid-chord line (43.15 deg of sweep: 46.85 deg
# from x towards y). Its constants start from the equivalent material of the NASA Nastran models
# of the wing (E1 3.1511 GPa, E2 0.4162 GPa, G12 0.4392 GPa, nu12 0.31, rho 381.98 kg/m^3;
# Kolonay 1996, as public aeroelastic codes quote it); the mass factor makes the plate the
# measured panel's 1.8628 kg (Yates), and E1, E2 (one factor, 1.0556) and G12 (0.8875) are then
# tuned on this 24 x 36 mesh to the measured first bending and first torsion, 9.60 and 38.10 Hz.
# It gives 50.11 Hz (measured 50.70) and 92.20 Hz (98.50) for the next two.
case: agard445_flutter_m096
reference:
  mach: 0.96
  density_kg_m3: 0.06339             # the measured flutter point's; the sweep sets it
  temperature_k: 257.82              # a = V / M = 321.885 m/s at the measured point (309.01 m/s)
  alpha_deg: 0
  chord_m: 0.558698                  # the root chord
  area_m2: 0.706294                  # both halves (a half model carries half of it)
  moment_point_m: [0.139675, 0, 0]   # the root's quarter chord
geometry:
  model: half
  wing:
    tip: flat
    stations:
      - {leading_edge_m: [0, 0, 0], chord_m: 0.558698, thickness: 0.04, section: table,
         section_file: ../share/airfoils/naca65a004.dat}
      - {leading_edge_m: [0.809625, 0.762, 0], chord_m: 0.368198, thickness: 0.04,
         section: table, section_file: ../share/airfoils/naca65a004.dat}
aerodynamics:
  model: cfd
  grid: {generator: wing_c_h, level: coarse}
  flux: {plugin: hllew}
  steady_iterations: 150             # alpha 0: the cruise is the symmetric flow; the residual
  multigrid_levels: 3                # stalls near 3 orders on this wing, CD holds 2 digits after
  residual_drop: 6                   # 100 (docs/agard445_flutter.md): the warning says so
  cfl: 50
structure:
  plugin: plate
  rigid: none                        # wall-mounted
  planform: wing
  root: clamped
  law: solid
  material: orthotropic
  e1_pa: 3.3264e9
  e2_pa: 0.4394e9
  g12_pa: 0.3898e9
  nu12: 0.31
  fibre_angle_deg: 46.85
  density_kg_m3: 381.98
  mass_factor: 1.10187               # 1.8628 kg
  depth: parabolic
  modes: 4
  damping_ratio: 0.0                 # the flutter boundary of the structure without damping
  chordwise_elements: 24
  spanwise_elements: 36
gust:                                # the excitation only, 8 m/s (1.5 deg) over 4 chords: the
                                     # warnings on its resolution do not touch the damping. The
  plugin: one_minus_cosine           # response is linear in it (q1 4.03 times 2 m/s's), and a
  amplitude_m_s: 8.0                 # larger one stands further above the subiterations' floor
  gradient_chords: 4
  start_chords: -0.5
time:
  dt: 0.5                            # c/V: 75 steps a cycle of the flutter mode
  steps: 300
  subiterations: 3
sweep:
  key: reference.density_kg_m3
  values: [0.05, 0.06, 0.07, 0.08]  # beyond 0.085 the growing motion leaves the linear range
  monitor: "q1 [-]"
  damping_column: "q1 [-]"
  damping_from_chords: 30            # after the gust and the higher modes' transient
  damping_floor: 0.01                # the wing's coupled modes leave small, poorly damped poles
  speed_index:
    semichord_m: 0.279349            # b_s, the root's
    torsion_mode: 2                  # omega_alpha: the first torsion, q2
    panel_mass_kg: 1.8628
    air_volume_m3: 0.130352          # the frustum: root and tip chords as diameters, the semispan
