# bad enumerator values: each message lists the allowed ones
schema_version: 1
field:
  length_m: 200
  width_m: 50
implement:
  kind: chisel_plow
plan:
  peripheral: spiral
  pass_rounding: floor
accounting: exact
