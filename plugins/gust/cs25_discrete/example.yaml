# The CS-25.341(a) gust of the longest gradient for an SST-sized aircraft at V_C (the weights
# and Z_mo are illustrative), the front two chords ahead at t = 0.
gust:
  plugin: cs25_discrete
  gradient_m: 107
  speed: vc
  z_mo_m: 15000
  mtow_kg: 2000
  mlw_kg: 1950
  mzfw_kg: 1900
  start_chords: -2.0
