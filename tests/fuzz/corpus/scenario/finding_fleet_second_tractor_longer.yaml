schema_version: 1
field: {width_m: 60, length_m: 120, headland_m: 7}
plan: {peripheral: semi_continuous}
fleet:
  - {count: 1}
  - {tractor: {min_turn_radius_m: 40, length_m: 8}}
