# A curved parcel of 1.50 ha as a GIS exports a GPS-traced boundary: parcel_curved.geojson, in
# longitude/latitude near 127.028° E, 37.510° N, 373 vertices 0.97–2.30 m apart, each within ±5 cm
# of the true sides. A strip 82–85 m wide and 214 m long whose long south-west side is an arc of
# 220 m bowed about 21 m into the field (as along a road's bend), the other long side straight;
# two corners of 69° where the arc meets the ends, two of 90°.
# Written by the tests' seeded parcel generator (tests/support/parcels.hpp; make_parcels is built
# with the tests in build/bin/):
#   make_parcels --kind curved_side --area-ha 1.5 --seed 2 --no-obstacles --name 'curved parcel' --lon 127.028 --lat 37.510 --out parcel_curved.geojson
schema_version: 1
name: curved parcel from a GPS-traced GeoJSON file
field:
  # 15 m: this machine's turns need 14.35–14.75 m on a rectangle of the parcel's area, L/W 2.5
  # (tillsim headland on a 77.5 m × 193.7 m field); at 10 m its Ω turns leave that field and this one.
  headland_m: 15
  boundary_file: parcel_curved.geojson
tractor:    {min_turn_radius_m: 4.5, length_m: 4.6, width_m: 2.4, rear_overhang_m: 1.0}
implement:  {width_m: 3.0, speed_km_h: 7, hitch_offset_m: 0.9, length_m: 2.0, body_width_m: 3.1, lateral_offset_m: 0}
plan:       {peripheral: best, arc_radius_m: 5.0}
