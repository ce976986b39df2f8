#!/usr/bin/env bash
# trax_add_executable() rebuilds a program when a header it includes changes, and only then:
# installs the toolchain into a temporary prefix, configures a copy of cmake-depfile/ (a
# program whose value lives in a header) with the given generator, builds it, rebuilds with
# nothing changed (nothing may run), touches the header (the programs must be rebuilt), edits
# it (the rebuilt programs must print the new value).
# Usage: cmake_depfile_test.sh BUILD_DIR SOURCE_DIR WORK_DIR GENERATOR
set -euo pipefail
build=$1 src=$2 work=$3 generator=$4
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cp -r "$src/tests/driver/cmake-depfile" "$work/src"
no_trax=NO_TRAX
if [ -f "$work/prefix/lib/libTRaX.so" ] && [ -x "$work/prefix/bin/trax-ld" ] &&
   [ -x "$work/prefix/bin/trax-sim" ]; then no_trax=""; fi
cmake -S "$work/src" -B "$work/student" -G "$generator" \
  -DCMAKE_PREFIX_PATH="$work/prefix" -DSTUDENT_NO_TRAX="$no_trax" > "$work/configure.log"

programs="$work/student/bin/shade-host"
[ -z "$no_trax" ] && programs="$programs $work/student/bin/shade"
stamp() { for p in $programs; do stat -c %y "$p"; done; }
run() { # prints what each program prints
  "$work/student/bin/shade-host" --tms 1 --tps 1 -o "$work/host.ppm"
  if [ -z "$no_trax" ]; then
    "$work/prefix/bin/trax-sim" "$work/student/bin/shade" -q --tms 1 --tps 1 -o "$work/sim.ppm"
  fi
}
expect() { # expect <value>: every program prints "brightness <value>"
  local out; out=$(run)
  local want=2
  [ -n "$no_trax" ] && want=1
  if [ "$(grep -c "^brightness $1\$" <<< "$out")" != "$want" ]; then
    echo "FAIL: expected 'brightness $1' from each program, got:"; echo "$out"; exit 1
  fi
}
fail() { echo "FAIL: $*"; exit 1; }

cmake --build "$work/student" > "$work/build1.log"
expect 1
before=$(stamp)

# Nothing changed: nothing is rebuilt.
sleep 1
cmake --build "$work/student" > "$work/build2.log"
grep -q "trax-cc" "$work/build2.log" && fail "a build with nothing changed ran trax-cc:" \
  "$(cat "$work/build2.log")"
[ "$(stamp)" = "$before" ] || fail "a build with nothing changed rewrote the programs"

# The header is newer: both programs are rebuilt.
touch "$work/src/include/brightness.h"
cmake --build "$work/student" > "$work/build3.log"
[ "$(grep -c "trax-cc" "$work/build3.log")" -ge 1 ] || fail "touching the header rebuilt nothing"
for p in $programs; do
  [ "$p" -nt "$work/src/include/brightness.h" ] || fail "$p was not rebuilt after the header changed"
done
touched=$(stamp)

# The header's value changes: the programs print the new one.
sleep 1
sed -i 's/return 1;/return 2;/' "$work/src/include/brightness.h"
cmake --build "$work/student" > "$work/build4.log"
[ "$(stamp)" != "$touched" ] || fail "editing the header rebuilt nothing"
expect 2
echo "student project ($generator): header edits rebuild the programs, nothing else does"
