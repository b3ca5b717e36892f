# CLI glue only: parsing, formatting, files. The model lives in tillsim::core.
add_executable(tillsim
  main.cpp
  cli_support.cpp
  cmd_closed_form.cpp
  cmd_run.cpp
  cmd_turn.cpp
  cmd_calibrate.cpp
  cmd_headland.cpp
  cmd_table1.cpp
  cmd_sweep.cpp
  cmd_figures.cpp
  cmd_rotary.cpp
  cmd_soil_movement.cpp
  cmd_sieve_fit.cpp
  cmd_sampler_bias.cpp
)
target_link_libraries(tillsim PRIVATE tillsim::core CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
