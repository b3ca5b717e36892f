# wrong types: a map and a sequence where a number is expected, a scalar where a section is
schema_version: 1
field:
  length_m: {value: 200}
  width_m: [50]
tractor: Ford NAA
