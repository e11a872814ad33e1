# A step of 1 deg in angle of attack everywhere at t = 0 (the indicial response of the flow).
gust:
  plugin: indicial_step
  alpha_deg: 1.0
