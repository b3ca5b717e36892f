schema_version: 1
name: "ÿþ€"
field: {length_m: 100, width_m: 50}
