# What a parallelogram's lean costs: the paper's 1 ha field (50 m ends, 200 m apart) with its sides
# leaning 0…30° from the passes, each of the methods that plan it (docs/studies.md).
schema_version: 1
name: skew of the paper field
scenario: ../paper/default.yaml
set: {plan.peripheral: best, field.shape: parallelogram}
axes:
  field.skew_deg: [0, 5, 10, 15, 20, 30]
