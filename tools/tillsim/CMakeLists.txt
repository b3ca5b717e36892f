# The command line: parsing, formatting, files. The model lives in the library; the subcommands
# are a library of their own (tillsim_cli: tillsim::cli::main) so that tests and other programs run
# them in-process, and the tillsim program is its main().
add_library(tillsim_cli
  cli.cpp
  cli_support.cpp
  cmd_closed_form.cpp
  cmd_run.cpp
  run_support.cpp
  cmd_report.cpp
  cmd_turn.cpp
  cmd_calibrate.cpp
  cmd_headland.cpp
  cmd_table1.cpp
  cmd_sweep.cpp
  cmd_figures.cpp
  cmd_plot.cpp
  cmd_rotary.cpp
  cmd_soil_movement.cpp
  cmd_sieve_fit.cpp
  cmd_sampler_bias.cpp
)
target_include_directories(tillsim_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tillsim_cli PUBLIC tillsim::tillsim PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
add_executable(tillsim main.cpp)
target_link_libraries(tillsim PRIVATE tillsim_cli)
