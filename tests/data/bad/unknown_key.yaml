# unknown keys: a near miss gets a suggestion, a far one does not
schema_version: 1
field:
  length_m: 200
  width_m: 50
  headlnd_m: 7
  colour: brown
