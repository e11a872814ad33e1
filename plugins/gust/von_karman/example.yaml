# Continuous turbulence of 1 m/s rms over 5 km of flight (CS-25.341(b)'s von Karman spectrum,
# L = 762 m), the front two chords ahead at t = 0.
gust:
  plugin: von_karman
  sigma_m_s: 1.0
  length_m: 5000
  seed: 7
  start_chords: -2.0
