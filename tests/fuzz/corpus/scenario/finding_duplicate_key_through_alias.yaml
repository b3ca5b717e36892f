schema_version: 1
field:
  &k length_m: 200
  width_m: 50
  *k : 30
