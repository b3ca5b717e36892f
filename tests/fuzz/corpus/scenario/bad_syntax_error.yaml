# syntax error: the flow map is never closed
schema_version: 1
field: {length_m: 200, width_m: 50
implement:
  width_m: 0.7
