# A square 0.5 ha field (L/W = 1): short passes, so turns weigh heavily.
schema_version: 1
name: square 0.5 ha
field: {length_m: 70.71, width_m: 70.71}
plan: {peripheral: best}
