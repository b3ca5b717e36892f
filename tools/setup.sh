#!/usr/bin/env bash
# Installs tillsim's Debian 12 packages (only those missing), configures and builds it in build/.
# Usage: tools/setup.sh [extra cmake -D options]
set -euo pipefail
cd "$(dirname "$0")/.."

# libompl-dev is for the tests only (exact Dubins/Reeds-Shepp lengths). Its CMake config links
# boost's serialization, filesystem and system .so files, which it does not depend on: hence the
# three libboost-*-dev packages. libpugixml-dev parses the SVG maps in the tests; OpenMPI builds
# tillsim-mpi; libbenchmark-dev builds the benchmarks (tillsim_bench); python3 runs the plain Python
# reference of the model (tools/reference) that a test holds tillsim to; GEOS checks boundary polygons
# and GDAL reads boundary files (GIS vector files); librsvg2-dev (found by pkg-config) renders charts
# to PNG. pybind11, python3-dev and NumPy build the Python module; pandas, pytest and matplotlib are
# for its tests and the worked example of docs/python.md.
packages=(cmake g++ make libeigen3-dev libbox2d-dev libyaml-cpp-dev libgtest-dev libgmock-dev libpugixml-dev
          libcli11-dev libfmt-dev nlohmann-json3-dev
          libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
          openmpi-bin libopenmpi-dev libbenchmark-dev python3 libgdal-dev libgeos-dev pkg-config librsvg2-dev
          pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-matplotlib)
# Packages only CI needs (.ci/run: clang for the fuzz harnesses), so that a user installs none of them.
packages+=(${TILLSIM_EXTRA_PACKAGES:-})
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "setup: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DTILLSIM_REQUIRE_MPI=ON "$@" >&2
cmake --build build -j"$(nproc)" >&2
