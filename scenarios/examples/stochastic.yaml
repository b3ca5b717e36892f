# The paper's own field (50 m × 200 m, headland 7 m, the Ford NAA with its two-bottom plow), run
# 1000 times with each turn, corner, reverse run and arc taking its regression's time plus a draw
# of the paper's own measured residuals about that line (Appendices 1-4). How wide is the total's
# 5-95 % band against the differences between the methods, and does the choice ever change?
schema_version: 1
name: paper field, measured scatter
field:      {width_m: 50, length_m: 200, headland_m: 7}
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:  {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}
plan:       {inner_pattern: gathering, section_m: 7, pass_rounding: ceil, peripheral: best, turn_policy: paper}
time_model:
  kind: paper
  stochastic: {replications: 1000, seed: 1, distribution: residuals}
accounting: discrete
