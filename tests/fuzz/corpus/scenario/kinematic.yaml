# The paper's setting on its default field, timed by the kinematic model instead of the measured
# regressions: every operation's time from its own path (arcs, straights, reverse legs, cusps,
# lifting and lowering) and the tractor's speeds. The tractor defaults are the joint fit of that
# model to the paper's Appendix 1 (`tillsim calibrate`); with `fastest` the planner may now choose
# turn types the paper never measured (fishtail, rs_ccc).
schema_version: 1
name: paper setting, kinematic time model
field: {length_m: 200, width_m: 50, headland_m: 7}
plan: {peripheral: best, turn_policy: fastest}
time_model: {kind: kinematic}
