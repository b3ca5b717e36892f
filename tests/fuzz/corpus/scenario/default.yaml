# The paper's setting (Ong & Lee, seed 000): Ford NAA, two-bottom 14" plow (b = 0.7 m) at 1 m/s,
# headland and land width 7 m, on a 1 ha field with L/W = 4. All four peripheral methods are
# simulated and the fastest is kept. The first README command runs this file.
schema_version: 1
name: paper default, 1 ha, L/W 4
field:      {length_m: 200, width_m: 50, headland_m: 7}
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:  {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}
plan:       {inner_pattern: gathering, section_m: 7, pass_rounding: ceil,
             peripheral: best, turn_policy: paper}
time_model: {kind: paper}
accounting: discrete
