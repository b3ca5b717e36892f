# integers: schema_version must be 1, plan.mixed_headland_strips 1 or 2
schema_version: 2
field:
  length_m: 200
  width_m: 50
plan:
  mixed_headland_strips: 1.5
