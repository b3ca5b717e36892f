schema_version: 1
name: "\e]0;title\a"
scenario: ../paper/default.yaml
set: {tractor.name: "\x01"}
axes: {tractor.name: [a, "b\e"]}
outputs: ["\e"]
