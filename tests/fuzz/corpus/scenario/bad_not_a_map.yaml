# not a map: the top level is a sequence
- schema_version: 1
- field: {length_m: 200, width_m: 50}
