# The paper's 1 ha field (50 m across the passes, 200 m along them) as a parallelogram: its two
# ends across the passes, its sides leaning 20° from them, as plots cut by a canal at an angle are.
# Its area is still 50 m × 200 m.
schema_version: 1
name: paper field as a parallelogram
field:
  length_m: 200
  width_m: 50
  headland_m: 7
  shape: parallelogram
  skew_deg: 20
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:  {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}
plan:       {inner_pattern: gathering, section_m: 7, pass_rounding: ceil, peripheral: best, turn_policy: paper}
time_model: {kind: paper}
accounting: discrete
