# many errors: every one is reported, in file order
schema_version: 1
field:
  length_m: 0
  widht_m: 50
  length_m: 300
tractor:
  min_turn_radius_m: small
implement: []
plan:
  inner_pattern: spiral
  section_m:
