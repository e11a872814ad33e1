# The gust of example_gust.csv (x in metres, w in m/s), its start two chords ahead at t = 0.
gust:
  plugin: gust_file
  file: example_gust.csv
  start_chords: -2.0
