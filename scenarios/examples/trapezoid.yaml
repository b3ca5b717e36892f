# The paper's 1 ha field as a trapezoid: both ends across the passes, the far one half the near
# one (66.7 m and 33.3 m, a mean width of 50 m), 200 m apart; its area is still 50 m × 200 m.
schema_version: 1
name: paper field as a trapezoid
field:
  length_m: 200
  width_m: 50
  headland_m: 7
  shape: trapezoid
  taper: 0.5
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:  {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}
plan:       {inner_pattern: gathering, section_m: 7, pass_rounding: ceil, peripheral: best, turn_policy: paper}
time_model: {kind: paper}
accounting: discrete
