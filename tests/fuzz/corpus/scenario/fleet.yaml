schema_version: 1
field: {width_m: 42, length_m: 80, headland_m: 7}
plan: {peripheral: best, fleet_assignment: round_robin}
fleet:
  - {count: 1}
  - {tractor: {name: other, min_turn_radius_m: 2.8}, implement: {speed_km_h: 4.5}}
