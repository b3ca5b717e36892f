# not a number
schema_version: 1
field:
  length_m: 200 m
  width_m: fifty
