# A U-shaped parcel of 1.48 ha as a GIS exports a GPS-traced boundary: parcel_u.geojson, in
# longitude/latitude near 127.035° E, 37.505° N, 699 vertices 0.45–1.82 m apart, each within ±5 cm
# of the true sides. A 129 m × 154 m block with a gap 45 m wide and 116 m deep cut into its north
# side (two reflex corners), leaving a west arm 54 m and an east arm 31 m wide on a base 38 m deep.
# Written by the tests' seeded parcel generator (tests/support/parcels.hpp; make_parcels is built
# with the tests in build/bin/):
#   make_parcels --kind u_shape --seed 3 --no-obstacles --name 'U parcel' --lon 127.035 --lat 37.505 --out parcel_u.geojson
schema_version: 1
name: U parcel from a GPS-traced GeoJSON file
field:
  # 15 m: this machine's turns need 14.35–14.50 m on a rectangle of the parcel's area, L/W 2.5
  # (tillsim headland on a 77 m × 192.5 m field); at 10 m its Ω turns leave that field and this one.
  headland_m: 15
  boundary_file: parcel_u.geojson
tractor:    {min_turn_radius_m: 4.5, length_m: 4.6, width_m: 2.4, rear_overhang_m: 1.0}
implement:  {width_m: 3.0, speed_km_h: 7, hitch_offset_m: 0.9, length_m: 2.0, body_width_m: 3.1, lateral_offset_m: 0}
plan:       {peripheral: best, arc_radius_m: 5.0}
