# The Table 1 grid (L/W 1 to 10 × 0.1 to 1 ha, every method, the fastest chosen) with each field run
# 1000 times under the paper's own measured scatter (scenarios/examples/stochastic.yaml explains
# the noise): the chosen method's 5 %, 50 % and 95 % totals, and how often each method would have
# been chosen. docs/validation.md reads it.
schema_version: 1
name: Table 1 grid under the measured scatter
scenario: ../paper/default.yaml
set: {plan.peripheral: best, time_model.stochastic.replications: 1000, time_model.stochastic.seed: 1}
axes:
  ratio: {from: 1, to: 10, step: 1}
  area_m2: {from: 1000, to: 10000, step: 1000}
outputs: [totals, methods, replications]
