# unknown section: 'fild' is no section, so field's required keys are missing as well
schema_version: 1
fild:
  length_m: 200
  width_m: 50
