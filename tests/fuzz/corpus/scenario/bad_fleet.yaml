schema_version: 1
field: {width_m: 42, length_m: 80}
fleet:
  - {count: 20, tractor: {min_turn_radius_m: -1}}
  - {implement: {width_m: 2}, extra: 1}
  - [1, 2]
