#!/usr/bin/env bash
# The main job: build the toolchain, compile the spheres sample with trax-cc, simulate it on a
# 32 TM x 32 TP chip with trax-sim's cycle-level model, write the image and print the statistics.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
build=${TRAX_BUILD_DIR:-$root/build}
out=${TRAX_DEMO_OUT:-$root/out}
mkdir -p "$out"

"$build/bin/trax-cc" -O2 "$root/samples/spheres/spheres.cpp" -o "$out/spheres"
"$build/bin/trax-sim" "$out/spheres" --timing --width 128 --height 128 \
  -o "$out/spheres.png" --stats "$out/spheres-stats.json"
echo "image: $out/spheres.png"
echo "statistics (JSON): $out/spheres-stats.json"
