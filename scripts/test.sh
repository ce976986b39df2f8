#!/usr/bin/env bash
# The test command (README, and CI's .ci/run): builds everything into build/ and runs every
# test there (GoogleTest and lit, both through ctest); then the same suite again under
# AddressSanitizer + UndefinedBehaviorSanitizer, with the fuzz replays and a short fuzzing
# run of every parser, in build-sanitize/ (scripts/sanitize.sh, docs/reliability.md).
# TRAX_SKIP_SANITIZE=1 runs only the first part. Extra arguments go to both ctest runs
# (e.g. -R sim).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
build=${TRAX_BUILD_DIR:-$root/build}
(cd "$build" && ctest --output-on-failure -j "${TRAX_JOBS:-$(nproc)}" "$@")
if [ "${TRAX_SKIP_SANITIZE:-0}" != 1 ]; then
  "$root/scripts/sanitize.sh" "$@"
fi
