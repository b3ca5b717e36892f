schema_version: 1
field: {width_m: 50, length_m: 200}
plan: {peripheral: mixed}
fleet:
  - {count: 1}
  - {implement: {kind: rotary_tiller}}
