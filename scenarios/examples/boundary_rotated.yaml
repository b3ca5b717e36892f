# The paper's 1 ha field (50 m × 200 m) given by its corners, turned 30° from the grid: a field
# from a survey or a GIS, in local metres. Its passes run along its longest edges (120°); the
# plans, times and clearance are those of scenarios/paper/default.yaml, in a frame turned with it
# (summary.json's field_frame says where that frame lies).
schema_version: 1
name: paper field, turned 30°, by its corners
field:
  headland_m: 7
  boundary_m: [[1000, 2000], [1043.30127018922, 2025], [943.30127018922, 2198.20508075689], [900, 2173.20508075689]]
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:  {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}
plan:       {inner_pattern: gathering, section_m: 7, pass_rounding: ceil, peripheral: best, turn_policy: paper}
time_model: {kind: paper}
accounting: discrete
