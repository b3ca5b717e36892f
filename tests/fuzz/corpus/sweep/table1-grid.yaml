# The grid of the paper's Table 1: L/W 1…10 × area 1000…10000 m², the paper's setting, the
# fastest of the four peripheral methods per field (100 fields).
schema_version: 1
name: Table 1 grid
scenario: ../paper/default.yaml
set: {plan.peripheral: best}
axes:
  ratio: {from: 1, to: 10, step: 1}
  area_m2: {from: 1000, to: 10000, step: 1000}
