# duplicate key: yaml-cpp keeps the first silently; the loader reports the second
schema_version: 1
field:
  length_m: 200
  width_m: 50
  width_m: 60
