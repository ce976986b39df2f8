#!/usr/bin/env bash
# trax-sim's command line: exit statuses (0 ok, 1 program fault, 2 usage/input error), one-line
# errors, image output, --stats JSON, --disassemble, and bit-identical results across host threads.
set -u
sim=$1
mkdemo=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
check() { # expected-status description command...
  local want=$1 what=$2
  shift 2
  "$@" >"$work/out" 2>"$work/err"
  local got=$?
  if [ "$got" != "$want" ]; then
    echo "FAIL: $what: exit $got, expected $want"; cat "$work/err"; fail=1
  fi
}
one_line_error() {
  if [ "$(wc -l <"$work/err")" != 1 ] || ! grep -q "^trax-sim: error: " "$work/err"; then
    echo "FAIL: $1: expected a one-line error, got:"; cat "$work/err"; fail=1
  fi
}

"$mkdemo" -o "$work/mandel.elf" --max-iterations 32 || { echo "FAIL: trax-mkdemo"; exit 1; }

check 0 "run with image and stats" "$sim" "$work/mandel.elf" --tms 4 --tps 8 --width 32 --height 16 \
  -o "$work/a.png" --stats "$work/a.json"
[ -s "$work/a.png" ] || { echo "FAIL: no image"; fail=1; }
grep -q '"instructions"' "$work/a.json" || { echo "FAIL: stats JSON"; fail=1; }
grep -q "instructions: " "$work/err" || { echo "FAIL: no summary"; fail=1; }
grep -q "M simulated instructions per second" "$work/err" || { echo "FAIL: no rate"; fail=1; }

for h in 1 2 3; do
  check 0 "ppm with $h host threads" "$sim" "$work/mandel.elf" --tms 4 --tps 8 --width 32 --height 16 \
    --host-threads $h -q -o "$work/h$h.ppm" --stats "$work/h$h.json"
  grep -v host_ "$work/h$h.json" | grep -v instructions_per_second >"$work/h$h.counts"
done
cmp -s "$work/h1.ppm" "$work/h2.ppm" && cmp -s "$work/h1.ppm" "$work/h3.ppm" ||
  { echo "FAIL: images differ across host threads"; fail=1; }
cmp -s "$work/h1.counts" "$work/h2.counts" && cmp -s "$work/h1.counts" "$work/h3.counts" ||
  { echo "FAIL: counts differ across host threads"; fail=1; }

check 0 "disassemble" "$sim" "$work/mandel.elf" --disassemble
grep -q "ginc t0, (zero)" "$work/out" || { echo "FAIL: disassembly"; fail=1; }

check 2 "missing file" "$sim" "$work/nonexistent.elf"
one_line_error "missing file"
printf 'not an elf' >"$work/junk.elf"
check 2 "malformed file" "$sim" "$work/junk.elf"
one_line_error "malformed file"
head -c 40 "$work/mandel.elf" >"$work/trunc.elf"
check 2 "truncated file" "$sim" "$work/trunc.elf"
one_line_error "truncated file"
cp "$work/mandel.elf" "$work/machine.elf"
printf '\xf3\x00' | dd of="$work/machine.elf" bs=1 seek=18 conv=notrunc status=none
check 2 "wrong e_machine" "$sim" "$work/machine.elf"
one_line_error "wrong e_machine"
check 2 "bad flag" "$sim" "$work/mandel.elf" --no-such-flag
one_line_error "bad flag"
check 2 "bad value" "$sim" "$work/mandel.elf" --tms zero
one_line_error "bad value"
check 2 "no program" "$sim"
check 2 "bad local store size" "$sim" "$work/mandel.elf" --local-store-size 1000
one_line_error "bad local store size"
check 0 "help" "$sim" --help

check 1 "instruction limit" "$sim" "$work/mandel.elf" --tms 1 --tps 1 --max-instructions 1000 -q
grep -q "fault in thread 0 (TM 0, TP 0) at pc 0x" "$work/err" || { echo "FAIL: fault report"; cat "$work/err"; fail=1; }
exit $fail
