#!/usr/bin/env bash
# The robustness run of docs/reliability.md, in one build directory (default build-sanitize):
# clang-19 with TRAX_FUZZ=ON, which instruments every tool, library and test with
# AddressSanitizer + UndefinedBehaviorSanitizer (and coverage for libFuzzer). Then ctest runs
# the whole suite in it: every unit and lit test under the sanitizers, the fuzz seed and
# regression replays, and a short fuzzing run of each parser (TRAX_FUZZ_SECONDS, default 10).
# One build, not a sanitizer build plus a fuzz build, to keep CI within its time budget.
# The benchmarks are not built (they are run by hand, from a normal build), and the numerical
# stress tests run a tenth of their rays (TRAX_STRESS_SCALE), to keep CI within its time.
# Environment: TRAX_SANITIZE_BUILD_DIR, TRAX_FUZZ_SECONDS, TRAX_STRESS_SCALE, TRAX_JOBS; extra
# ctest arguments are passed through (e.g. -L fuzz for the fuzzing runs alone).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=${TRAX_JOBS:-$(nproc)}
build=${TRAX_SANITIZE_BUILD_DIR:-$root/build-sanitize}
"$root/scripts/setup-deps.sh"

# Any report fails the test that hit it; leaks count. allow_user_poisoning=0: LLVM's
# BumpPtrAllocator poisons slabs from the instrumented code inlined into our files, while the
# uninstrumented libLLVM allocates from the same slabs without unpoisoning (false
# use-after-poison on every MCExpr; docs/reliability.md).
export ASAN_OPTIONS=${ASAN_OPTIONS:-allow_user_poisoning=0:detect_leaks=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export TRAX_STRESS_SCALE=${TRAX_STRESS_SCALE:-0.1}

if [ ! -f "$build/build.ninja" ]; then
  # -O1 -g1: reports with source lines, a build about as quick as -O2's. NDEBUG as in Debian's
  # libLLVM: some LLVM classes differ without it, and the backend plugin then crashes.
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELEASE=-O1 -g1 -DNDEBUG" \
    -DCMAKE_C_COMPILER=clang-19 -DCMAKE_CXX_COMPILER=clang++-19 -DTRAX_FUZZ=ON \
    -DTRAX_BENCHMARKS=OFF -DTRAX_FUZZ_SECONDS="${TRAX_FUZZ_SECONDS:-10}"
elif [ -n "${TRAX_FUZZ_SECONDS:-}" ]; then
  cmake "$build" -DTRAX_FUZZ_SECONDS="$TRAX_FUZZ_SECONDS" >/dev/null
fi
cmake --build "$build" -j "$jobs"
cd "$build"
# The CMake-package tests check build-system integration (depfiles, install), which the
# sanitizers add nothing to; the first, uninstrumented run has them. (CI time: docs/reliability.md.)
ctest --output-on-failure -j "$jobs" -E '^cmake-' "$@"
