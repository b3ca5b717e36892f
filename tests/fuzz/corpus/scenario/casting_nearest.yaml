# Casting (outer-return) lands and round-to-nearest pass counts: 30.2 m of inner width is 43.14
# passes of 0.7 m, so 43 passes leave a 0.1 m strip unplowed, which the summary reports.
schema_version: 1
name: casting, nearest rounding
field: {length_m: 120, width_m: 44.2, headland_m: 7}
plan: {inner_pattern: casting, pass_rounding: nearest, peripheral: semi_continuous}
