#!/usr/bin/env python3
"""Static instructions per function of the samples, TRaX against rv32imf on the same IR.

  bench/codegen/samples_rv32.py [--build DIR] [--check] [sample ...]

Each sample (default: all five) is compiled by trax-cc -O2 to the linked program's IR
(trax-cc -emit-llvm: the sample, the runtime, and the runtime library's helpers such as
__udivdi3 and memcpy). That IR goes to trax-llc -O2 and, with only its target triple
changed (the data layouts are identical), to llc-19 -mtriple=riscv32 -mattr=+m,+f -O2
--fp-contract=off (TRaX's default chip has no FMA either). The table gives the static
instruction count of every function both define. On rv32imf the TRaX operations
(__trax_* functions, global-memory loads through their own address space) are plain
calls and loads, so the program's own function (everything is inlined into _start)
favours TRaX; the runtime library's helpers compare like for like. --check fails when
TRaX needs more instructions than rv32imf for a function.
"""
import argparse
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare import LLVM_BIN, count_asm  # noqa: E402
from sample_ir import ROOT, SAMPLES, program_ir, run  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--check", action="store_true",
                    help="fail when TRaX needs more instructions than rv32imf")
    ap.add_argument("samples", nargs="*")
    args = ap.parse_args()
    bindir = os.path.join(os.path.abspath(args.build), "bin")
    longer = []
    print("| sample | function | rv32imf no fma | TRaX |")
    print("|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.samples or SAMPLES:
            base = os.path.join(tmp, name)
            program_ir(bindir, name, base + ".ll", "samples_rv32.py")
            ir = open(base + ".ll").read()
            open(base + ".rv.ll", "w").write(
                re.sub(r'^target triple = ".*"$', 'target triple = "riscv32-unknown-elf"',
                       ir, flags=re.M))
            run([f"{LLVM_BIN}/llc", "-mtriple=riscv32", "-mattr=+m,+f", "-O2",
                 "--fp-contract=off", base + ".rv.ll", "-o", base + ".rv.s"],
                "samples_rv32.py")
            run([f"{bindir}/trax-llc", "-O2", base + ".ll", "-o", base + ".s"],
                "samples_rv32.py")
            rv, tx = count_asm(base + ".rv.s"), count_asm(base + ".s")
            for func in sorted(set(rv) & set(tx)):
                r, t = rv[func]["insns"], tx[func]["insns"]
                if not r and not t:
                    continue  # data only (__trax_slots)
                print(f"| {name} | `{func}` | {r} | {t} |")
                if t > r:
                    longer.append(f"{name}: {func} ({t} > {r})")
    for entry in longer:
        print(f"samples_rv32.py: TRaX needs more instructions than rv32imf: {entry}",
              file=sys.stderr)
    return 1 if args.check and longer else 0


if __name__ == "__main__":
    sys.exit(main())
