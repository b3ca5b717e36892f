# The paper's field given by its corners, turned 30°, with a 49 m implement: the errors blamed
# field.width_m and field.length_m, keys the file does not have; now field.boundary_m.
schema_version: 1
field:
  headland_m: 7
  boundary_m: [[1000, 2000], [1043.30127018922, 2025], [943.30127018922, 2198.20508075689], [900, 2173.20508075689]]
implement: {width_m: 49}
