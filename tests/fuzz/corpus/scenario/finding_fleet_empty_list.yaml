schema_version: 1
field: {width_m: 50, length_m: 200}
fleet: []
