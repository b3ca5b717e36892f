# two documents: a scenario file holds one
schema_version: 1
field: {length_m: 200, width_m: 50}
---
schema_version: 1
