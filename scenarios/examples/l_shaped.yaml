# An L-shaped field of 1.2 ha in local metres: a 100 m × 60 m block with a 40 m × 150 m arm on its
# west side (the rest of the block was cut off by a farm road). Its passes run north–south, along
# its longest edge; the arm's passes and the block's are cut apart at the inner corner and joined
# by transfers, and the headland turns the inner corner (a reflex corner) as well as the outer ones.
schema_version: 1
name: L-shaped field
field:
  headland_m: 7
  boundary_m: [[0, 0], [100, 0], [100, 60], [40, 60], [40, 150], [0, 150]]
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:  {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}
plan:       {inner_pattern: gathering, section_m: 7, pass_rounding: ceil, peripheral: best, turn_policy: paper}
time_model: {kind: paper}
accounting: discrete
