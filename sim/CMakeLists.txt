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

# One library per module, each linking only the modules below it: the graph below is the design's
# (docs/design.md), and the include-graph test checks every #include of the sources against it.
# tillsim_module(NAME SOURCES … [DEPENDS module …] [THIRD_PARTY target …]): the module's own
# dependencies are PUBLIC (its headers include theirs); third-party libraries are PRIVATE unless
# the module's public headers need them (only Eigen and Threads).
set(TILLSIM_MODULE_GRAPH "")
function(tillsim_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS;THIRD_PARTY;PUBLIC_THIRD_PARTY" ${ARGN})
  add_library(tillsim_${name} ${M_SOURCES})
  add_library(tillsim::${name} ALIAS tillsim_${name})
  set_target_properties(tillsim_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tillsim_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  foreach(dep IN LISTS M_DEPENDS)
    target_link_libraries(tillsim_${name} PUBLIC tillsim_${dep})
  endforeach()
  target_link_libraries(tillsim_${name} PUBLIC ${M_PUBLIC_THIRD_PARTY} PRIVATE ${M_THIRD_PARTY})
  set_property(GLOBAL APPEND PROPERTY TILLSIM_MODULES ${name})
  string(JOIN ";" deps ${M_DEPENDS})
  set(TILLSIM_MODULE_GRAPH "${TILLSIM_MODULE_GRAPH}set(TILLSIM_DEPENDS_${name} \"${deps}\")\n" PARENT_SCOPE)
endfunction()

find_package(Threads REQUIRED)
include(GNUInstallDirs)

tillsim_module(core SOURCES core/csv.cpp core/hash.cpp core/diagnostic.cpp core/io.cpp core/memory.cpp core/output_path.cpp core/tidy.cpp
                            core/utf8.cpp core/version.cpp
               PUBLIC_THIRD_PARTY Eigen3::Eigen Threads::Threads THIRD_PARTY fmt::fmt)
tillsim_module(des SOURCES des/simulation.cpp)
tillsim_module(path SOURCES path/path.cpp DEPENDS core)
if(TILLSIM_WITH_GDAL)
  tillsim_module(field SOURCES field/field.cpp field/shape.cpp field/narrow.cpp field/region.cpp field/sides.cpp field/polyline.cpp field/boundary_file.cpp DEPENDS core
                 THIRD_PARTY fmt::fmt GEOS::geos_c GDAL::GDAL)
else()
  tillsim_module(field SOURCES field/field.cpp field/shape.cpp field/narrow.cpp field/region.cpp field/sides.cpp field/polyline.cpp field/no_boundary_file.cpp DEPENDS core
                 THIRD_PARTY fmt::fmt GEOS::geos_c)
endif()
tillsim_module(rotary SOURCES rotary/kinematics.cpp DEPENDS core THIRD_PARTY fmt::fmt)
tillsim_module(analytic SOURCES analytic/turn_time.cpp analytic/formulas.cpp analytic/table1.cpp
                                ${CMAKE_CURRENT_BINARY_DIR}/table1_data.cpp
               DEPENDS core THIRD_PARTY fmt::fmt)
tillsim_module(soil SOURCES soil/movement.cpp soil/transfer.cpp soil/weibull.cpp soil/sieve_fit.cpp soil/clod_defaults.cpp
                            soil/pass_outcomes.cpp soil/sampler_bias.cpp ${CMAKE_CURRENT_BINARY_DIR}/clod_defaults_data.cpp
                            ${CMAKE_CURRENT_BINARY_DIR}/pitch_series_data.cpp
               DEPENDS core THIRD_PARTY fmt::fmt)
tillsim_module(turn SOURCES turn/turn_type.cpp turn/turn_path.cpp DEPENDS path THIRD_PARTY fmt::fmt)
tillsim_module(vehicle SOURCES vehicle/footprint.cpp vehicle/rotary_tiller.cpp DEPENDS core rotary THIRD_PARTY fmt::fmt)
tillsim_module(route SOURCES route/operation.cpp DEPENDS path turn)
tillsim_module(timing SOURCES timing/paper_time_model.cpp timing/kinematic_time_model.cpp timing/registry.cpp timing/calibrate.cpp timing/noise.cpp
                              ${CMAKE_CURRENT_BINARY_DIR}/appendix_data.cpp
               DEPENDS core path turn vehicle route analytic THIRD_PARTY fmt::fmt)
tillsim_module(check SOURCES check/clearance.cpp check/footprint_gap.cpp check/box2d_clearance.cpp check/analytic_clearance.cpp
                             check/boundary_index.cpp check/polygon_clearance.cpp DEPENDS core field path turn vehicle
               THIRD_PARTY box2d::box2d)
tillsim_module(plan SOURCES plan/plan_def.cpp plan/plan.cpp plan/planner_base.cpp plan/discrete_planner.cpp
                            plan/fractional_planner.cpp plan/rectangle_planner.cpp plan/polygon_bunds.cpp plan/inside_route.cpp plan/region_planner.cpp plan/registry.cpp plan/methods/mixed.cpp plan/methods/back.cpp
                            plan/methods/semi_continuous.cpp plan/methods/continuous.cpp plan/patterns/gathering.cpp
                            plan/patterns/casting.cpp
               DEPENDS core field vehicle path turn route timing THIRD_PARTY fmt::fmt)
tillsim_module(scenario SOURCES scenario/check.cpp scenario/echo.cpp scenario/yaml_document.cpp scenario/schema.cpp
                                scenario/walk.cpp scenario/scenario_reader.cpp scenario/sweep_reader.cpp scenario/field_shape.cpp scenario/noise_data.cpp
               DEPENDS core field vehicle turn plan timing check soil
               THIRD_PARTY fmt::fmt nlohmann_json::nlohmann_json yaml-cpp::yaml-cpp)
tillsim_module(run SOURCES run/run.cpp run/world.cpp run/replications.cpp run/fleet.cpp run/headland.cpp run/driving_angle.cpp DEPENDS scenario plan route timing des analytic check vehicle soil field
               THIRD_PARTY fmt::fmt)
# PNG output through librsvg and cairo where they are found (tools/setup.sh installs them); else
# report/no_png.cpp, and `--out x.png` is refused.
if(TILLSIM_WITH_PNG)
  set(tillsim_png report/png.cpp)
  set(tillsim_png_libs PkgConfig::RSVG)
else()
  set(tillsim_png report/no_png.cpp)
  set(tillsim_png_libs "")
endif()
tillsim_module(report SOURCES report/report.cpp report/rotary_report.cpp report/svg_plot.cpp report/field_map.cpp report/path_geojson.cpp
                              report/figures.cpp report/table_plot.cpp report/bar_chart.cpp report/html_report.cpp report/markup.cpp ${tillsim_png}
               DEPENDS run scenario analytic timing vehicle soil plan field route core
               THIRD_PARTY fmt::fmt nlohmann_json::nlohmann_json ${tillsim_png_libs})
tillsim_module(sweep SOURCES sweep/sweep.cpp sweep/part_files.cpp sweep/progress.cpp DEPENDS run scenario plan core
               THIRD_PARTY fmt::fmt nlohmann_json::nlohmann_json)
tillsim_module(facade SOURCES facade/tillsim.cpp DEPENDS scenario run)

# The whole library: what a program links (tillsim::tillsim).
add_library(tillsim_lib INTERFACE)
add_library(tillsim::tillsim ALIAS tillsim_lib)
set_target_properties(tillsim_lib PROPERTIES EXPORT_NAME tillsim)
get_property(modules GLOBAL PROPERTY TILLSIM_MODULES)
foreach(m IN LISTS modules)
  target_link_libraries(tillsim_lib INTERFACE tillsim_${m})
endforeach()
set_property(GLOBAL PROPERTY TILLSIM_MODULE_TARGETS ${modules})
file(WRITE ${PROJECT_BINARY_DIR}/module_graph.cmake "set(TILLSIM_MODULES \"${modules}\")\n${TILLSIM_MODULE_GRAPH}")

# The commit the build was configured from (re-read when CMake reruns; "unknown" without git).
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse --short=12 HEAD OUTPUT_VARIABLE TILLSIM_SOURCE_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_rc)
if(NOT git_rc EQUAL 0 OR TILLSIM_SOURCE_REVISION STREQUAL "")
  set(TILLSIM_SOURCE_REVISION "unknown")
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)  # written on every commit and checkout
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/.git/logs/HEAD)
endif()
# Only version.cpp reads these, so a new commit rebuilds one file.
set_source_files_properties(core/version.cpp PROPERTIES COMPILE_DEFINITIONS
                            "TILLSIM_VERSION=\"${PROJECT_VERSION}\";TILLSIM_SOURCE_REVISION=\"${TILLSIM_SOURCE_REVISION}\"")
