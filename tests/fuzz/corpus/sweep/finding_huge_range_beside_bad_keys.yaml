schema_version: 1
scenario: ../paper/default.yaml
axes:
  clearance.margin_m: {from: 1, to: 90, step: 1e-5}
  plan.arc_radius_m: {from: 1, to: 91, =tep: 1e-5}
  field.headland_m: {f>om: 1, to: 91, step: 1e-5}
