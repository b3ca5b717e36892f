schema_version: 1
name: "plot \e[31mA\x01\0"
field: {width_m: 50, length_m: 200}
tractor: {name: "\x7f"}
fleet: [{tractor: {name: "\t"}}]
