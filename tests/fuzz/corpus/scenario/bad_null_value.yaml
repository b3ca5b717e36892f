# null value: 'width_m:' with nothing after it is reported at the key, not at the next line
schema_version: 1
field:
  length_m: 200
  width_m:
implement:
  width_m: 0.7
