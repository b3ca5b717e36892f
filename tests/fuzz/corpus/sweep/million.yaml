# A million fields: 1000 L/W ratios × 1000 areas over the Table 1 ranges, the paper's setting,
# the fastest of the four peripheral methods per field.
schema_version: 1
name: a million fields
scenario: ../paper/default.yaml
set: {plan.peripheral: best}
axes:
  ratio: {from: 1, to: 10, count: 1000}
  area_m2: {from: 1000, to: 10000, count: 1000}
