# missing required keys: schema_version (reported at 1:1) and field.width_m (at 'field:')
name: no version
field:
  length_m: 200
