# Four fields, every output group, clearance measured: the rows of every column.
schema_version: 1
name: small grid
scenario: ../paper/default.yaml
set: {plan.peripheral: best, clearance.mode: report}
axes:
  ratio: [1, 2]
  area_m2: {from: 1000, to: 5000, count: 2}
outputs: [totals, breakdown, closed_form, efficiency, methods, clearance]
