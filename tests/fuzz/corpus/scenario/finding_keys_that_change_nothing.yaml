schema_version: 1
field: {width_m: 50, length_m: 200, crs: EPSG:3857, boundary_feature: plot 3}
plan: {fleet_assignment: round_robin, fleet_entry_interval_s: 60, mixed_headland_strips: 1, arc_radius_m: 4}
clearance: {mode: off, step_m: 0.05}
