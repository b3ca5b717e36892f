# Casting (outer-return) lands and round-to-nearest pass counts: 30.5 m of width is not a whole
# number of 0.7 m passes, so the summary reports the strip left unplowed.
schema_version: 1
name: casting, nearest rounding
field: {length_m: 120, width_m: 44.5, headland_m: 7}
plan: {inner_pattern: casting, pass_rounding: nearest, peripheral: semi_continuous}
