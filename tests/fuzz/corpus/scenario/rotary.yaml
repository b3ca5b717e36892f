# The paper's field (Ong & Lee, seed 000: 1 ha, L/W = 4, headland and land width 7 m, the Ford NAA)
# tilled with the rotary tiller of seed 001's standard case: tip radius r = 25 cm, one blade per
# cutting plane, 375 rpm and a pitch of 8 cm, hence 0.5 m/s, at a depth of 12 cm.
# Assumed, not from either seed: the working width 1.6 m, and the tiller's footprint (hitch
# offset, length and overall width, with the side drive) — estimates for a 1.6 m tiller on a
# 30 hp tractor. The time model is the kinematic one (a rotary's default: the paper's regressions
# were measured with a plow). `best` skips the methods with reverse-plowing runs (mixed, back,
# continuous): a rotary is never driven backwards engaged.
schema_version: 1
name: paper field, rotary tiller (seed 001 standard case)
field:      {length_m: 200, width_m: 50, headland_m: 7}
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:
  kind: rotary_tiller
  width_m: 1.6
  radius_m: 0.25
  blades_per_plane: 1
  rotor_rpm: 375
  pitch_m: 0.08
  depth_m: 0.12
  hitch_offset_m: 0.5
  length_m: 1.0
  body_width_m: 1.75
plan:       {inner_pattern: gathering, section_m: 7, pass_rounding: ceil,
             peripheral: best, turn_policy: paper}
accounting: discrete
