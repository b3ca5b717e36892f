schema_version: 1
name: alias
scenario: ../paper/default.yaml
axes:
  &k ratio: [1, 2]
  *k : [3]
