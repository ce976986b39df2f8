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
# The JSON has the run's statistics under the documented keys (StatsJsonTest checks every value).
if ! python3 - "$dir/s.json" <<'PY'; then
import json, sys
j = json.load(open(sys.argv[1]))
need = ["mode", "program", "fault", "cycles", "clock_ghz", "frame_seconds", "frames_per_second",
        "instructions", "chip", "per_tm", "l2", "dram", "bandwidth_gbps", "atomics", "barriers",
        "area_energy", "host"]
missing = [k for k in need if k not in j]
missing += ["chip." + k for k in ["ipc", "ipc_per_tm", "issue_rate", "stall_cycles", "units", "l1",
                                  "instruction_mix"] if k not in j["chip"]]
assert not missing, "missing: %s" % missing
assert j["program"].endswith("m.elf") and j["fault"] is None, (j["program"], j["fault"])
assert len(j["per_tm"]) == 2 and len(j["dram"]["channels"]) == 4
assert abs(j["frame_seconds"] - j["cycles"] / 1e9) < 1e-15
PY
  echo "FAIL: $dir/s.json lacks statistics"
  fail=1
fi
# Nothing but the summary on stderr when it is a file: no progress bar (no carriage return or
# escape sequence). The bar itself: tests/timing/ProgressTest.cpp.
if grep -q $'[\r\x1b]' "$dir/err"; then
  echo "FAIL: progress drawn on a stderr that is a file"
  fail=1
fi
# Identical cycles, statistics and image for 1 and 2 host threads (the host figures aside).
check "one host thread" 0 "$sim" "$dir/m.elf" --timing --tms 2 --tps 4 --width 8 --height 8 \
  --host-threads 1 --stats "$dir/h1.json" -o "$dir/h1.ppm" -q
check "two host threads" 0 "$sim" "$dir/m.elf" --timing --tms 2 --tps 4 --width 8 --height 8 \
  --host-threads 2 --stats "$dir/h2.json" -o "$dir/h2.ppm" -q
if ! cmp -s "$dir/h1.ppm" "$dir/h2.ppm" || ! python3 - "$dir/h1.json" "$dir/h2.json" <<'PY'; then
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert a["host"]["threads"] == 1 and b["host"]["threads"] == 2
del a["host"], b["host"]
assert a == b
PY
  echo "FAIL: results differ between 1 and 2 host threads"
  fail=1
fi
# The clock sets times and bandwidths.
check "clock" 0 "$sim" "$dir/m.elf" --timing --tms 2 --tps 4 --width 8 --height 8 --clock-ghz 2 \
  --stats "$dir/c2.json" -q
if ! python3 - "$dir/h1.json" "$dir/c2.json" <<'PY'; then
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert b["clock_ghz"] == 2 and abs(b["frame_seconds"] - b["cycles"] / 2e9) < 1e-15
assert b["frames_per_second"] > a["frames_per_second"]
PY
  echo "FAIL: --clock-ghz 2 not used for the frame time"
  fail=1
fi

# simtrax's options give the model of the equivalent configuration lines (configs/course.config).
check "icache options" 0 "$sim" "$dir/m.elf" --timing --tms 2 --tps 4 --width 8 --height 8 \
  --num-icaches 4 --num-icache-banks 16 --stats "$dir/i1.json" -q
check "course configuration" 0 "$sim" "$dir/m.elf" --tms 2 --tps 4 --width 8 --height 8 \
  --config-file "$(dirname "$0")/../../configs/course.config" --stats "$dir/i2.json" -q
check "no L2" 0 "$sim" "$dir/m.elf" --timing --tms 2 --tps 4 --width 8 --height 8 --l2-off \
  --stats "$dir/l2off.json" -q
if ! python3 - "$dir/i1.json" "$dir/i2.json" "$dir/h1.json" "$dir/l2off.json" <<'PY'; then
import json, sys
a, b, default, nol2 = (json.load(open(f)) for f in sys.argv[1:5])
for j in (a, b):
    del j["host"], j["program"]
assert a == b
assert a["chip"]["stall_cycles"]["instruction_fetch"] < default["chip"]["stall_cycles"]["instruction_fetch"]
assert nol2["l2"][0]["accesses"] == 0 and default["l2"][0]["accesses"] > 0
PY
  echo "FAIL: --num-icaches/--num-icache-banks differ from configs/course.config, or --l2-off"
  fail=1
fi

check "functional run" 0 "$sim" "$dir/m.elf" --tms 2 --tps 4 --width 8 --height 8 -o "$dir/f.ppm"
if ! cmp -s "$dir/t.ppm" "$dir/f.ppm"; then
  echo "FAIL: timing and functional images differ"
  fail=1
fi

printf 'FPADD 2 2\nFPMULL 2 1\n' >"$dir/bad.config"
check "bad configuration" 2 "$sim" "$dir/m.elf" --config-file "$dir/bad.config" --width 4 --height 4
expect_in "$dir/err" "bad.config:2: unknown keyword \`FPMULL\`"
printf '# chip\n\nFPADD 2 2\nCLOCK 0\n' >"$dir/clock.config"
check "impossible value" 2 "$sim" "$dir/m.elf" --config-file "$dir/clock.config" --width 4 --height 4
expect_in "$dir/err" "clock.config:4: CLOCK must be between 0.001 and 1000 GHz"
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
