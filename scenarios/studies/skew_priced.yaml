# What a parallelogram's lean costs: the paper's 1 ha field (50 m ends, 200 m apart) with its sides
# leaning 0…30° from the passes, each of the methods that plan it (docs/studies.md). Transfers priced at 1 m/s.
schema_version: 1
name: skew of the paper field
scenario: ../paper/default.yaml
set: {plan.peripheral: best, time_model.transfer_speed_m_s: 1.0, field.shape: parallelogram}
axes:
  field.skew_deg: [0, 5, 10, 15, 20, 30]
