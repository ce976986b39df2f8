#!/usr/bin/env bash
# Installs what is missing, then configures and builds everything into build/ (CMake + Ninja).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup-deps.sh"
build=${TRAX_BUILD_DIR:-$root/build}
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=${TRAX_BUILD_TYPE:-Release} \
    -DCMAKE_C_COMPILER=${CC:-gcc} -DCMAKE_CXX_COMPILER=${CXX:-g++} ${TRAX_CMAKE_ARGS:-}
fi
cmake --build "$build" -j "${TRAX_JOBS:-$(nproc)}"
