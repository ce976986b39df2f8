#!/usr/bin/env bash
# Builds everything, then runs every test (GoogleTest and lit, both through ctest).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
build=${TRAX_BUILD_DIR:-$root/build}
cd "$build"
ctest --output-on-failure -j "${TRAX_JOBS:-$(nproc)}" "$@"
