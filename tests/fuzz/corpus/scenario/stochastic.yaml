schema_version: 1
field: {width_m: 30, length_m: 60, headland_m: 7}
plan: {peripheral: best}
time_model:
  kind: paper
  stochastic: {replications: 20, seed: 5, distribution: normal}
