schema_version: 1
field: {width_m: 30, length_m: 60}
accounting: fractional
time_model: {stochastic: {replications: 0, seed: -1, distribution: uniform, data: ""}}
