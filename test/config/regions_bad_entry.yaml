# a region table whose first entry has a negative size (kick_sim --regions refuses it)
precise:
  - {bearing_deg: 0, back_m: -0.01, front_m: 0, right_m: 0, left_m: 0}
