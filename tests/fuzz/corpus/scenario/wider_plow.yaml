# Another tractor: a three-bottom 16" plow (1.2 m) at 1.4 m/s with a 3.5 m turning radius, lands
# of 8.4 m (7 passes), on a 2 ha field. Time coefficients stay the paper's; change them under
# time_model to study measured turns of this tractor. Published coefficients do not apply here.
schema_version: 1
name: wider plow, 2 ha
field: {length_m: 250, width_m: 80, headland_m: 8.4}
tractor: {name: generic 60 hp, min_turn_radius_m: 3.5}
implement: {kind: moldboard_plow, width_m: 1.2, speed_m_s: 1.4}
plan: {section_m: 8.4, peripheral: best, turn_policy: fastest}
