# out of range: sizes and speeds > 0, transfer speed >= 0, fit coefficients finite
schema_version: 1
field:
  length_m: 200
  width_m: -3
time_model:
  transfer_speed_m_s: -1
  arc_speed_m_s: 0
  turn_u: {slope_s_per_m: .nan, intercept_s: -4}
