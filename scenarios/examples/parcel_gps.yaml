# A five-cornered parcel of 0.70 ha as a GIS exports a GPS-traced boundary: parcel_gps.geojson, in
# longitude/latitude near 127.040° E, 37.498° N, 326 vertices 0.47–1.66 m apart, each within ±5 cm
# of the true sides. Sides of 59, 48, 64, 75 and 87 m, its corners 85°–125°; the 48 m south-west
# side is an arc bowed about 5 m into the field.
# Written by the tests' seeded parcel generator (tests/support/parcels.hpp; make_parcels is built
# with the tests in build/bin/):
#   make_parcels --kind curved_side --corners 5 --area-ha 0.7 --seed 8 --no-obstacles --name 'GPS parcel' --lon 127.040 --lat 37.498 --out parcel_gps.geojson
schema_version: 1
name: GPS-traced parcel with a curved side
field:
  # 15 m: this machine's turns need 14.35–14.45 m on a rectangle of the parcel's area, L/W 2.5
  # (tillsim headland on a 52.9 m × 132.3 m field); at 10 m its Ω turns leave that field and this one.
  headland_m: 15
  boundary_file: parcel_gps.geojson
tractor:    {min_turn_radius_m: 4.5, length_m: 4.6, width_m: 2.4, rear_overhang_m: 1.0}
implement:  {width_m: 3.0, speed_km_h: 7, hitch_offset_m: 0.9, length_m: 2.0, body_width_m: 3.1, lateral_offset_m: 0}
plan:       {peripheral: best, arc_radius_m: 5.0}
