find_package(GTest 1.12 REQUIRED)
include(GoogleTest)

# One binary per area; test names read as the behaviour they pin down.
function(tillsim_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE tillsim::tillsim GTest::gtest_main fmt::fmt nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
    TILLSIM_EXE="$<TARGET_FILE:tillsim>"
    TILLSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30)
endfunction()

# Seeded parcels like a GIS exports them (tests/support/parcels.hpp), for the tests and the shipped
# examples: a library of the tests', and make_parcels, which writes one as GeoJSON; neither installed.
add_library(tillsim_test_parcels STATIC support/parcels.cpp support/parcels_geojson.cpp)
target_include_directories(tillsim_test_parcels PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tillsim_test_parcels PUBLIC tillsim::tillsim PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
add_executable(make_parcels support/make_parcels.cpp)
target_link_libraries(make_parcels PRIVATE tillsim_test_parcels CLI11::CLI11 fmt::fmt)
tillsim_test(parcels_test unit/support/parcels_test.cpp)
target_link_libraries(parcels_test PRIVATE tillsim_test_parcels)
# The planner on 200 generated parcels, and on every shape with both machines and every method:
# long (minutes; ten times that under the sanitizers), so outside the sanitizer pass (label long),
# where the shape tests and the examples of the outputs fixture plan the same code.
add_executable(parcels_plan_test unit/plan/parcels_plan_test.cpp)
target_link_libraries(parcels_plan_test PRIVATE tillsim_test_parcels tillsim::tillsim GTest::gtest_main fmt::fmt)
gtest_discover_tests(parcels_plan_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS long TIMEOUT 900)
add_executable(region_planner_test unit/plan/region_planner_test.cpp)
target_link_libraries(region_planner_test PRIVATE tillsim::tillsim GTest::gtest_main fmt::fmt)
gtest_discover_tests(region_planner_test DISCOVERY_TIMEOUT 30 PROPERTIES LABELS long TIMEOUT 900)
target_compile_definitions(parcels_test PRIVATE MAKE_PARCELS_EXE="$<TARGET_FILE:make_parcels>")
add_dependencies(parcels_test make_parcels)

tillsim_test(analytic_test
  unit/analytic/turn_time_test.cpp
  unit/analytic/formulas_test.cpp
  unit/analytic/table1_test.cpp)
tillsim_test(engine_test
  unit/des/simulation_test.cpp
  unit/plan/plan_test.cpp
  unit/run/clearance_run_test.cpp
  unit/run/world_test.cpp
  unit/run/headland_search_test.cpp
  unit/run/driving_angle_test.cpp
  unit/run/replications_test.cpp
  unit/run/fleet_test.cpp
  unit/sweep/sweep_run_test.cpp
  unit/run/polygon_plan_guard_test.cpp
  analytic/engine_vs_closed_form_test.cpp)
# OMPL (Debian's libompl-dev) is the reference for exact Dubins and Reeds-Shepp lengths, in tests only.
find_package(ompl 1.5 REQUIRED)
tillsim_test(turn_test unit/turn/turn_path_test.cpp)
target_include_directories(turn_test SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(turn_test PRIVATE ${OMPL_LIBRARIES})
tillsim_test(timing_test unit/timing/time_model_test.cpp)
tillsim_test(field_test unit/field/sides_test.cpp unit/field/simplify_test.cpp unit/field/polyline_test.cpp)
tillsim_test(check_test unit/check/clearance_test.cpp unit/check/polygon_clearance_test.cpp)
tillsim_test(rotary_test unit/rotary/kinematics_test.cpp)
tillsim_test(soil_movement_test unit/soil/movement_test.cpp unit/soil/transfer_test.cpp)
tillsim_test(core_test
  unit/core/diagnostic_test.cpp
  unit/core/io_test.cpp unit/core/csv_test.cpp unit/core/utf8_test.cpp unit/core/parallel_test.cpp)
tillsim_test(scenario_test unit/scenario/loader_test.cpp unit/scenario/rotary_scenario_test.cpp unit/scenario/boundary_test.cpp unit/scenario/shape_test.cpp
  unit/scenario/polygon_guard_test.cpp
  unit/scenario/hostile_input_test.cpp unit/scenario/hostile_values_test.cpp)
# The boundary tests read path.geojson back with GDAL itself.
if(TILLSIM_WITH_GDAL)
  target_link_libraries(scenario_test PRIVATE GDAL::GDAL)
  target_compile_definitions(scenario_test PRIVATE TILLSIM_TEST_GDAL=1)
endif()
# pugixml (Debian's libpugixml-dev) parses the SVG maps, in tests only.
find_package(pugixml 1.11 REQUIRED)
tillsim_test(report_test unit/report/field_map_test.cpp unit/report/figures_test.cpp unit/report/table_plot_test.cpp
  unit/report/bar_chart_test.cpp unit/report/svg_plot_test.cpp)
target_link_libraries(report_test PRIVATE pugixml::pugixml)
tillsim_test(soil_clods_test
  unit/soil/sieve_fit_test.cpp
  unit/soil/clod_defaults_test.cpp
  unit/soil/sampler_bias_test.cpp)
tillsim_test(soil_clods_cli_test cli/soil_clods_cli_test.cpp)
add_dependencies(soil_clods_cli_test tillsim)
tillsim_test(cli_test
  cli/cli_test.cpp
  cli/sweep_test.cpp
  cli/rotary_run_test.cpp
  cli/run_rough_edges_test.cpp
  cli/tutorial_test.cpp
  cli/plot_cli_test.cpp
  cli/input_files_test.cpp
  cli/headland_cli_test.cpp)
target_link_libraries(cli_test PRIVATE pugixml::pugixml)
if(TILLSIM_WITH_PNG)
  target_compile_definitions(cli_test PRIVATE TILLSIM_TEST_PNG=1)
endif()
add_dependencies(cli_test tillsim)
tillsim_test(soil_movement_cli_test cli/soil_movement_cli_test.cpp)
add_dependencies(soil_movement_cli_test tillsim)
tillsim_test(numeric_input_cli_test cli/numeric_input_cli_test.cpp)
add_dependencies(numeric_input_cli_test tillsim)
tillsim_test(report_cli_test cli/report_cli_test.cpp)
add_dependencies(report_cli_test tillsim)
# The report page rendered by headless Chromium (skipped without it); label browser, so that a
# pass can leave it out (ctest -LE browser).
add_test(NAME report_browser
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_browser_test.sh $<TARGET_FILE:tillsim> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/report_browser)
set_tests_properties(report_browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 400)

# The fuzz harnesses' corpora, replayed (tests/fuzz; docs/reliability.md).
add_subdirectory(fuzz)

# The MPI runner against the serial sweep, with 2 ranks; outside the sanitizer pass (label mpi).
if(TARGET tillsim-mpi)
  add_test(NAME sweep_mpi
           COMMAND ${CMAKE_COMMAND} -DMPIEXEC=${MPIEXEC_EXECUTABLE} -DNP_FLAG=${MPIEXEC_NUMPROC_FLAG}
                   -DTILLSIM=$<TARGET_FILE:tillsim> -DTILLSIM_MPI=$<TARGET_FILE:tillsim-mpi>
                   -DSWEEP=${PROJECT_SOURCE_DIR}/scenarios/sweeps/table1-grid.yaml
                   -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi -P ${CMAKE_CURRENT_SOURCE_DIR}/mpi_sweep.cmake)
  set_tests_properties(sweep_mpi PROPERTIES LABELS mpi TIMEOUT 300
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# Benchmarks (Google Benchmark, Debian's libbenchmark-dev): a separate binary, not part of ctest.
if(TILLSIM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(tillsim_bench bench/bench.cpp)
  target_link_libraries(tillsim_bench PRIVATE tillsim::tillsim benchmark::benchmark)
endif()

# The outputs of every shipped scenario, Table 1, the figures and the closed forms against the
# recorded fixture, byte for byte (tests/outputs/generate.sh says how to record it).
add_test(NAME outputs_fixture
         COMMAND bash -c "rm -rf \"$1\" && \"${CMAKE_CURRENT_SOURCE_DIR}/outputs/generate.sh\" \"$0\" \"$1\" && diff -r \"${CMAKE_CURRENT_SOURCE_DIR}/outputs/expected\" \"$1\""
                 $<TARGET_FILE:tillsim> ${CMAKE_CURRENT_BINARY_DIR}/outputs_now)
# About 7 s in Release; the sanitizer build takes many times that.
set_tests_properties(outputs_fixture PROPERTIES TIMEOUT 900)

# The plain Python reference of the discrete model (tools/reference) against tillsim: every
# method's total, refusal and best on 210 fields (skipped without python3).
add_test(NAME reference_python
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reference/reference_test.sh $<TARGET_FILE:tillsim> ${PROJECT_SOURCE_DIR})
set_tests_properties(reference_python PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# A peripheral method registered from a test file, offered by best, the schema, sweeps and the
# command line (called in-process): a binary of its own, so the other tests see the built-ins only.
tillsim_test(registered_method_test unit/plan/registered_method_test.cpp)
target_link_libraries(registered_method_test PRIVATE tillsim_cli)
tillsim_test(registered_time_model_test unit/timing/registered_time_model_test.cpp)
target_link_libraries(registered_time_model_test PRIVATE tillsim_cli)
tillsim_test(facade_test unit/facade/facade_test.cpp)

# The module graph enforced: every #include against the graph the build declares. The second test
# runs it on a tree with an include upwards (tests/data/include_graph) and must fail.
add_test(NAME include_graph
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGRAPH=${PROJECT_BINARY_DIR}/module_graph.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/include_graph.cmake)
add_test(NAME include_graph_catches_an_upward_include
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/include_graph
                 -DGRAPH=${PROJECT_BINARY_DIR}/module_graph.cmake -P ${CMAKE_CURRENT_SOURCE_DIR}/include_graph.cmake)
# Passes only on this exact complaint (the script's own errors would fail it too).
set_tests_properties(include_graph_catches_an_upward_include PROPERTIES PASS_REGULAR_EXPRESSION
  "sim/plan/upward.cpp: includes tillsim/run/run.hpp, of module 'run', which module 'plan' does not depend on")

# The Python module's suites (pytest, with the interpreter the module is built for), one test per
# file: its results against the command line's on the shipped scenarios and sweeps.
if(TILLSIM_WITH_PYTHON)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest" RESULT_VARIABLE tillsim_no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(tillsim_no_pytest)
    message(FATAL_ERROR "The Python tests need pytest for ${Python_EXECUTABLE} (Debian: python3-pytest; tools/setup.sh "
                        "installs it), or -DTILLSIM_WITH_PYTHON=OFF")
  endif()
  file(GLOB tillsim_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(t IN LISTS tillsim_python_tests)
    get_filename_component(n ${t} NAME_WE)
    add_test(NAME python_${n} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${n} PROPERTIES LABELS python TIMEOUT 600 ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TILLSIM_CLI=$<TARGET_FILE:tillsim>;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
  endforeach()
  # test_run runs every shipped scenario twice (the command line and Python): the three GPS-traced
  # parcel examples take about 140 s of CPU of its 150.
  set_tests_properties(python_test_run PROPERTIES TIMEOUT 1500)
endif()
