# The closed form's own accounting (real pass and section counts, section-average turn times):
# the totals equal the exact closed form (and the repaired one for mixed).
schema_version: 1
name: fractional accounting
field: {length_m: 150, width_m: 35}
plan: {peripheral: best}
accounting: fractional
