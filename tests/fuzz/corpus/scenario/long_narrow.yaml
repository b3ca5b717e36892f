# A long, narrow 0.6 ha strip (L/W = 15): few turns, and the ring methods pay for two long sides.
schema_version: 1
name: long narrow strip
field: {length_m: 300, width_m: 20}
plan: {peripheral: best}
