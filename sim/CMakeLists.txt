# The paper's data (Table 1, the appendix measurements) are CSV files in scenarios/paper/, built
# into the library so the tillsim binary needs no data path at run time.
function(tillsim_embed csv template out)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${csv})
  file(READ ${csv} TILLSIM_EMBEDDED_CSV)
  configure_file(${template} ${out} @ONLY)
endfunction()
tillsim_embed(${PROJECT_SOURCE_DIR}/scenarios/paper/table1_printed.csv analytic/table1_data.cpp.in
              ${CMAKE_CURRENT_BINARY_DIR}/table1_data.cpp)
tillsim_embed(${PROJECT_SOURCE_DIR}/scenarios/paper/appendix_measurements.csv timing/appendix_data.cpp.in
              ${CMAKE_CURRENT_BINARY_DIR}/appendix_data.cpp)
tillsim_embed(${PROJECT_SOURCE_DIR}/scenarios/soil/movement_pitch_series.csv soil/pitch_series_data.cpp.in
              ${CMAKE_CURRENT_BINARY_DIR}/pitch_series_data.cpp)
# The clod-size defaults of seed 002 (docs/soil-clods.md).
tillsim_embed(${PROJECT_SOURCE_DIR}/scenarios/soil/clod_defaults.csv soil/clod_defaults_data.cpp.in
              ${CMAKE_CURRENT_BINARY_DIR}/clod_defaults_data.cpp)

add_library(tillsim_core
  core/csv.cpp
  core/diagnostic.cpp
  core/io.cpp
  core/memory.cpp
  core/tidy.cpp
  core/utf8.cpp
  core/version.cpp
  analytic/turn_time.cpp
  analytic/formulas.cpp
  analytic/table1.cpp
  des/simulation.cpp
  field/field.cpp
  path/path.cpp
  turn/turn_type.cpp
  turn/turn_path.cpp
  vehicle/footprint.cpp
  vehicle/rotary_tiller.cpp
  check/clearance.cpp
  check/box2d_clearance.cpp
  plan/plan_def.cpp
  plan/plan.cpp
  timing/paper_time_model.cpp
  timing/kinematic_time_model.cpp
  scenario/check.cpp
  run/run.cpp
  report/report.cpp
  report/rotary_report.cpp
  report/svg_plot.cpp
  report/field_map.cpp
  report/figures.cpp
  scenario/yaml_document.cpp
  scenario/yaml_loader.cpp
  sweep/sweep.cpp
  rotary/kinematics.cpp
  timing/calibrate.cpp
  soil/movement.cpp
  soil/transfer.cpp
  soil/weibull.cpp
  soil/sieve_fit.cpp
  soil/clod_defaults.cpp
  soil/pass_outcomes.cpp
  soil/sampler_bias.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/clod_defaults_data.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/table1_data.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/appendix_data.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/pitch_series_data.cpp
)
add_library(tillsim::core ALIAS tillsim_core)
target_include_directories(tillsim_core PUBLIC ${PROJECT_SOURCE_DIR}/include)
# The commit the build was configured from (re-read when CMake reruns; "unknown" without git).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD OUTPUT_VARIABLE TILLSIM_SOURCE_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_rc)
if(NOT git_rc EQUAL 0 OR TILLSIM_SOURCE_REVISION STREQUAL "")
  set(TILLSIM_SOURCE_REVISION "unknown")
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)  # written on every commit and checkout
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)
endif()
target_compile_definitions(tillsim_core PRIVATE TILLSIM_VERSION="${PROJECT_VERSION}"
                                               TILLSIM_SOURCE_REVISION="${TILLSIM_SOURCE_REVISION}")
find_package(Threads REQUIRED)
target_link_libraries(tillsim_core PUBLIC Eigen3::Eigen Threads::Threads PRIVATE fmt::fmt nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp box2d::box2d)
