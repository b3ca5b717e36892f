# A field read from a GIS file: field_utm.geojson holds a 35 m × 250 m plot in UTM zone 52N
# (EPSG:32652) metres; GDAL reads it and tillsim plans it in local metres from the whole metre
# below its south-west corner. Any vector file GDAL reads works the same (Shapefile, GeoPackage,
# KML, CSV with WKT), in any CRS GDAL knows.
schema_version: 1
name: north plot from a GeoJSON file
field:
  headland_m: 7
  boundary_file: field_utm.geojson
  boundary_feature: north plot
tractor:    {name: Ford NAA, min_turn_radius_m: 2.65}
implement:  {kind: moldboard_plow, width_m: 0.7, speed_m_s: 1.0}
plan:       {peripheral: best}
