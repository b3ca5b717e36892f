# What a trapezoid's taper costs: the paper's 1 ha field (mean width 50 m, 200 m long) with its far
# end 1…0.25 times its near one, each of the methods that plan it (docs/studies.md). Transfers priced at 1 m/s.
schema_version: 1
name: taper of the paper field
scenario: ../paper/default.yaml
set: {plan.peripheral: best, time_model.transfer_speed_m_s: 1.0, field.shape: trapezoid}
axes:
  field.taper: [1, 0.9, 0.75, 0.5, 0.25]
