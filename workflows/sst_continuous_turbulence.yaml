# The NAL SST experimental airplane, rigid, free in plunge and pitch about its centre of
# gravity, flying 150 km through continuous turbulence (CS-25.341(b): the von Karman spectrum,
# L = 762 m) of 1 m/s rms, with the quasi-steady model, so that the loads' rms are A-bar.
#
#   gustwb run workflows/sst_continuous_turbulence.yaml
#
# Then the same with the indicial strip model (Wagner's and Kuessner's lift lag). Writes
# turbulence.csv (sigma, A-bar and N0 of dn, CL, Cm and theta, from each model's time history and
# from the frequency domain, and the limit increments U_sigma A-bar at U_sigma = 22.92 m/s TAS)
# and spectra.csv (their PSDs, and the von Karman target of w_g).
# Mass, inertia, centre of gravity and derivatives are those of sst_quasi_steady_1mcos_pitch.
case: sst_continuous_turbulence
reference:
  mach: 0.9
  altitude_m: 9000
  alpha_deg: 2.14
  chord_m: 2.754
  area_m2: 10.12
  moment_point_m: [6.05266, 0, 0]   # the centre of gravity
aerodynamics:
  model: quasi_steady
  cl_alpha_per_rad: 2.15
  cl_0: 0.10841
  cm_alpha_per_rad: -1.2
  cm_q_per_rad: -2.0
compare_with:                      # the same turbulence with the lift's lag
  model: indicial_strip
  cl_alpha_per_rad: 2.15
  cl_0: 0.10841
  cm_alpha_per_rad: -1.2
  cm_q_per_rad: -2.0
structure:
  plugin: rigid_plunge_pitch
  mass_kg: 1950
  iyy_kg_m2: 10632
  cg_m: [6.05266, 0, 0]
gust:
  plugin: von_karman
  sigma_m_s: 1.0
  length_m: 150000
  shortest_wavelength_chords: 2.0
  seed: 1
  # The design condition (the weights and Z_mo of sst_cs25_sweep): U_sigma of CS-25.341(b)(3),
  # and in turbulence.csv each load's limit increment U_sigma A-bar.
  speed: vc
  z_mo_m: 15000
  mtow_kg: 2000
  mlw_kg: 1950
  mzfw_kg: 1900
time:
  dt: 0.25
  steps: 220000
  subiterations: 3
