# Two tractors share a 2 ha field (100 m × 200 m, headland 7 m): the paper's Ford NAA with its
# two-bottom plow, and a second machine with the same plow pulled faster (4.5 km/h against the
# NAA's 3.6 km/h) on a tractor that turns a little wider. The inner lands are split into two
# contiguous blocks balanced by each machine's own times; the headlands or ring follow once every
# land is done, worked by the machine that finishes its lands first.
schema_version: 1
name: two tractors, 2 ha
field:      {width_m: 100, length_m: 200, headland_m: 7}
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:  {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}
plan:       {inner_pattern: gathering, section_m: 7, pass_rounding: ceil, peripheral: best, turn_policy: paper,
             fleet_assignment: balanced}
fleet:
  - {count: 1}
  - tractor: {name: second tractor, min_turn_radius_m: 2.8}
    implement: {speed_km_h: 4.5}
time_model: {kind: paper}
accounting: discrete
