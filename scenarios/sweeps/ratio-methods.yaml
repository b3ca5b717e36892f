# The paper's 1 ha field at L/W 1 to 10 (the area kept, W = √(A / ratio)), each of the four
# peripheral methods: how the shape's cost differs by method (docs/cli.md draws it).
schema_version: 1
name: L/W by method
scenario: ../paper/default.yaml
axes:
  plan.peripheral: [mixed, back, semi_continuous, continuous]
  ratio: {from: 1, to: 10, step: 0.5}
outputs: [totals, efficiency]
