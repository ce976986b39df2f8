#!/usr/bin/env bash
# trax-sim --timing from the command line: exit statuses, error messages, summary and JSON.
# Usage: cli-test.sh TRAX-SIM TRAX-MKDEMO
set -u
sim=$1 mkdemo=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check() { # description, expected status, command...
  local what=$1 want=$2
  shift 2
  "$@" >"$dir/out" 2>"$dir/err"
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"
    cat "$dir/err"
    fail=1
  fi
}
expect_in() { # file, text
  if ! grep -qF -- "$2" "$1"; then
    echo "FAIL: '$2' not in $1:"
    cat "$1"
    fail=1
  fi
}

"$mkdemo" -o "$dir/m.elf" --max-iterations 16 || exit 1
check "timing run" 0 "$sim" "$dir/m.elf" --timing --tms 2 --tps 4 --width 8 --height 8 \
  --stats "$dir/s.json" -o "$dir/t.ppm"
expect_in "$dir/err" "timing: "
expect_in "$dir/err" " cycles, "
expect_in "$dir/s.json" '"mode": "timing"'
expect_in "$dir/s.json" '"cycles": '
check "functional run" 0 "$sim" "$dir/m.elf" --tms 2 --tps 4 --width 8 --height 8 -o "$dir/f.ppm"
if ! cmp -s "$dir/t.ppm" "$dir/f.ppm"; then
  echo "FAIL: timing and functional images differ"
  fail=1
fi

printf 'FPADD 2 2\nFPMULL 2 1\n' >"$dir/bad.config"
check "bad configuration" 2 "$sim" "$dir/m.elf" --config-file "$dir/bad.config" --width 4 --height 4
expect_in "$dir/err" "bad.config:2: unknown keyword \`FPMULL\`"
check "missing configuration" 2 "$sim" "$dir/m.elf" --config-file "$dir/none.config"
printf 'L1 1 8192 4 3\n' >"$dir/lines.config"
check "line sizes" 2 "$sim" "$dir/m.elf" --config-file "$dir/lines.config" --width 4 --height 4
expect_in "$dir/err" "L1 and L2 line sizes must match"

printf 'FPADD 2 2\nICACHE 1 1 4\nDRAM flat\n' >"$dir/ok.config"
check "configuration file implies --timing" 0 "$sim" "$dir/m.elf" --config-file "$dir/ok.config" \
  --width 4 --height 4 --l1-off
expect_in "$dir/err" "DRAM (flat latency)"
check "stop cycle" 0 "$sim" "$dir/m.elf" --timing --stop-cycle 100 --tms 1 --tps 1 --width 4 --height 4
expect_in "$dir/err" "stopped at --stop-cycle"
check "cycle limit" 1 "$sim" "$dir/m.elf" --max-cycles 100 --tms 1 --tps 2 --width 4 --height 4
expect_in "$dir/err" "cycle limit reached (--max-cycles)"
expect_in "$dir/err" "the run reached cycle 100: 2 threads still run"
expect_in "$dir/err" "runnable at pc 0x00001018: thread 1"
check "cycle limit not reached" 0 "$sim" "$dir/m.elf" --max-cycles 100000000 --tms 1 --tps 2 \
  --width 4 --height 4

exit $fail
