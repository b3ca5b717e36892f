# The paper's setting on its default 1 ha field (L/W = 4), periphery plowed by the semi_continuous method
# (seed 000 §III.2; docs/formulas.md §5, docs/validation.md §2).
schema_version: 1
name: paper, semi_continuous
field:      {length_m: 200, width_m: 50, headland_m: 7}
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:  {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}
plan:       {inner_pattern: gathering, section_m: 7, pass_rounding: ceil,
             peripheral: semi_continuous, turn_policy: paper}
time_model: {kind: paper}
accounting: discrete
