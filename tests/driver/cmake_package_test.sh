#!/usr/bin/env bash
# Installs the toolchain into a temporary prefix, then configures and builds a student's
# project with find_package(TRaX) + trax_add_executable and runs the result.
# Usage: cmake_package_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
no_trax=NO_TRAX
if [ -f "$work/prefix/lib/libTRaX.so" ] && [ -x "$work/prefix/bin/trax-ld" ]; then no_trax=""; fi
cmake -S "$src/tests/driver/cmake-package" -B "$work/student" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DSTUDENT_NO_TRAX="$no_trax" > "$work/configure.log"
cmake --build "$work/student" > "$work/build.log"
"$work/student/bin/raytracer-host" --tms 1 --tps 2 -o "$work/host.ppm" | grep -q "raytracer done"
if [ -z "$no_trax" ] && [ -x "$work/prefix/bin/trax-sim" ]; then
  "$work/prefix/bin/trax-sim" "$work/student/bin/raytracer" -q --tms 1 --tps 2 \
    -o "$work/sim.ppm" | grep -q "raytracer done"
  cmp "$work/host.ppm" "$work/sim.ppm"
  echo "student project: TRaX and host builds agree"
else
  echo "student project: host build runs (no backend installed)"
fi
