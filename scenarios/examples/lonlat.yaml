# A field from a GeoJSON file in longitude/latitude (WGS 84, as RFC 7946 has it, no CRS member):
# field_lonlat.geojson holds a four-sided plot by a river near 127.03° E, 37.50° N, of 1.08 ha,
# its north end narrower than its south one and its sides not parallel.
# GDAL projects it to the UTM zone of its centroid (52N); its passes run along its longest edge,
# and path.geojson comes back in longitude/latitude.
schema_version: 1
name: river plot from a longitude/latitude GeoJSON file
field:
  headland_m: 7
  boundary_file: field_lonlat.geojson
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:  {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}
plan:       {inner_pattern: gathering, section_m: 7, pass_rounding: ceil, peripheral: best, turn_policy: paper}
time_model: {kind: paper}
accounting: discrete
