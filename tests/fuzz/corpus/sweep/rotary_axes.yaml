schema_version: 1
name: rotary pitch
set: {implement.kind: rotary_tiller, field.length_m: 100, field.width_m: 40}
axes:
  implement.pitch_m: [0.03, 0.05]
  implement.rotor_rpm: {from: 200, to: 400, step: 100}
