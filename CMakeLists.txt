cmake_minimum_required(VERSION 3.25)
project(tillsim VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Discrete-event field-operation simulator for tractor tillage")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TILLSIM_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(TILLSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TILLSIM_REQUIRE_MPI "Fail unless OpenMPI is found and tillsim-mpi is built" OFF)
option(TILLSIM_BUILD_BENCHMARKS "Build the Google Benchmark suite (tillsim_bench)" ${PROJECT_IS_TOP_LEVEL})
option(TILLSIM_WITH_GDAL "Read field boundaries from GIS files with GDAL (libgdal-dev)" ON)
option(TILLSIM_WITH_PYTHON "Build the Python module (pybind11-dev, python3-dev, python3-numpy)" ON)
option(TILLSIM_FUZZ "Build the libFuzzer harnesses tillsim_fuzz_* (clang only; docs/reliability.md)" OFF)

# Every dependency is a Debian 12 package (see tools/setup.sh); nothing is downloaded.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d 2.4...<3 REQUIRED)          # the range keeps Box2D v3's C API out
find_package(yaml-cpp 0.7 REQUIRED)
if(NOT TARGET yaml-cpp::yaml-cpp)
  add_library(yaml-cpp::yaml-cpp ALIAS yaml-cpp) # 0.7 exports the plain name only
endif()
find_package(CLI11 2.1 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
# GEOS checks boundary polygons; GDAL reads and projects boundary files (without it, -DTILLSIM_WITH_GDAL=OFF,
# a boundary is given as field.boundary_m only).
find_package(GEOS 3.11 REQUIRED CONFIG)
if(TILLSIM_WITH_GDAL)
  find_package(GDAL 3.6 REQUIRED CONFIG)
endif()
# The Python module is built for Debian's interpreter, the one its python3-* packages (NumPy, pandas,
# pytest) belong to, even where another python3 comes first on PATH; -DPython_EXECUTABLE=... chooses another.
if(TILLSIM_WITH_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module NumPy)
  find_package(pybind11 2.10 REQUIRED CONFIG)
endif()
# librsvg and cairo (librsvg2-dev) render charts to PNG; without them tillsim writes SVG only.
option(TILLSIM_WITH_PNG "Render charts to PNG with librsvg (librsvg2-dev), when found" ON)
if(TILLSIM_WITH_PNG)
  find_package(PkgConfig)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(RSVG IMPORTED_TARGET librsvg-2.0 cairo)
  endif()
  if(NOT RSVG_FOUND)
    message(STATUS "librsvg-2.0 and cairo not found: building without PNG output")
    set(TILLSIM_WITH_PNG OFF)
  endif()
endif()
# OpenMPI (libopenmpi-dev) is optional: without it there is no tillsim-mpi.
if(TILLSIM_REQUIRE_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
else()
  find_package(MPI COMPONENTS CXX)
endif()

# Same results on every build: no fused multiply-add contraction behind our back.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
if(TILLSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TILLSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TILLSIM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer in every object; only the harness executables link libFuzzer itself.
  add_compile_options(-fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=fuzzer-no-link)
  # Eigen and Box2D at -O0 under the sanitizers run the 1 ha scenario in 10 s, not 0.1 s: a Debug
  # fuzz build is optimised a little, its assertions kept.
  if(CMAKE_BUILD_TYPE STREQUAL "Debug")
    add_compile_options(-O1)
  endif()
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
include(GNUInstallDirs)
# Installed programs find tillsim's own shared libraries (-DBUILD_SHARED_LIBS=ON) beside them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

add_subdirectory(sim)
add_subdirectory(tools)

# Install: the programs, the headers, every module library and the CMake package, so that an outside
# project's find_package(tillsim CONFIG REQUIRED) and target_link_libraries(app PRIVATE
# tillsim::tillsim) build (docs/design.md, "Using tillsim from another program").
include(CMakePackageConfigHelpers)
get_property(tillsim_modules GLOBAL PROPERTY TILLSIM_MODULE_TARGETS)
list(TRANSFORM tillsim_modules PREPEND tillsim_)
set(tillsim_programs tillsim)
if(TARGET tillsim-mpi)
  list(APPEND tillsim_programs tillsim-mpi)
endif()
install(TARGETS ${tillsim_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(TARGETS tillsim_lib ${tillsim_modules} EXPORT tillsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/tillsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
install(EXPORT tillsimTargets NAMESPACE tillsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tillsim COMPONENT development)
configure_package_config_file(cmake/tillsimConfig.cmake.in ${PROJECT_BINARY_DIR}/tillsimConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tillsim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/tillsimConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/tillsimConfig.cmake ${PROJECT_BINARY_DIR}/tillsimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tillsim COMPONENT development)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# A Debian package (cpack -G DEB in the build folder): the programs, and what building against
# tillsim needs. Its dependencies are Debian's packages, named by dpkg-shlibdeps for the programs
# and listed for the headers and the static libraries.
set(CPACK_PACKAGE_NAME tillsim)
set(CPACK_PACKAGE_VENDOR "tillsim")
set(CPACK_PACKAGE_CONTACT "tillsim maintainers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4), libfmt-dev (>= 9), nlohmann-json3-dev (>= 3.11), libbox2d-dev (>= 2.4), libyaml-cpp-dev (>= 0.7), libgeos-dev (>= 3.11), libgdal-dev (>= 3.6)")
if(TILLSIM_WITH_PYTHON)
  # The module is built for one minor version of Python (its file name says cpython-3XY).
  math(EXPR tillsim_python_next "${Python_VERSION_MINOR} + 1")
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}), python3 (<< ${Python_VERSION_MAJOR}.${tillsim_python_next}), python3-numpy")
endif()
if(TILLSIM_WITH_PNG)
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS ", librsvg2-dev (>= 2.52), pkg-config")
endif()
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)

if(TILLSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
