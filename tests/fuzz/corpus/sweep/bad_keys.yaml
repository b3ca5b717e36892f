schema_version: 1
name: bad keys
axes:
  field.widht_m: [1, 2]
  ratio: {from: 1, to: 0, step: 0}
  plan.peripheral: [mixed, sideways]
outputs: [totals, nothing]
