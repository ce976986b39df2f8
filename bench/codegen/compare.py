#!/usr/bin/env python3
"""Code quality of the TRaX backend against LLVM's RISC-V backend on the same IR.

  bench/codegen/compare.py [--build DIR] [--check] [file.c ...]

Each C file (default: bench/codegen/*.c) is compiled once by clang-19 for rv32imf at -O2
to LLVM IR. The comparison is feature-matched, in two pairs on that same IR:
  - TRaX's default chip (no FMA unit: trax-llc -O2) against rv32imf without fused
    multiply-add (llc-19 -mtriple=riscv32 -mattr=+m,+f --fp-contract=off: llvm.fmuladd
    becomes fmul + fadd, as on TRaX; the script checks that no fmadd is left);
  - TRaX +fma (trax-llc -O2 -mattr=+fma) against rv32imf as it is (fmadd.s for fmuladd).
The IR is retargeted for TRaX (triple changed, RISC-V function attributes dropped; the
data layouts are identical). Per function it prints a Markdown table of static
instruction counts, spill/reload instructions, and spills/reloads the register allocator
reports inside loops. --check exits 1 when TRaX needs more instructions than rv32imf in
either pair for a function, or spills inside a loop.
"""
import argparse
import glob
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LLVM_BIN = "/usr/lib/llvm-19/bin"


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"compare.py: {' '.join(cmd)} failed:\n{r.stderr}")
    return r.stdout


def retarget(ir):
    """riscv32 IR to TRaX IR: the data layout is the same; the triple and the RISC-V
    function attributes are not."""
    ir = re.sub(r'^target triple = ".*"$', 'target triple = "trax-unknown-elf"', ir,
                flags=re.M)
    ir = re.sub(r' "target-(cpu|features|abi)"="[^"]*"', "", ir)
    return ir


def count_asm(path):
    """Per function: instructions, and spill/reload instructions (asm comments)."""
    counts = {}
    func = None
    for line in open(path):
        m = re.match(r"^([A-Za-z_][\w.]*):", line)
        if m and not m.group(1).startswith(".L"):
            func = m.group(1)
            counts[func] = {"insns": 0, "spills": 0}
            continue
        if line.startswith(".Lfunc_end"):
            func = None
            continue
        if func and re.match(r"^\t[a-z]", line):
            counts[func]["insns"] += 1
            if "Folded Spill" in line or "Folded Reload" in line:
                counts[func]["spills"] += 1
    return counts


def loop_spills(remarks_path):
    """Spills + reloads the register allocator generated inside loops, per function."""
    result = {}
    if not os.path.exists(remarks_path):
        return result
    for doc in open(remarks_path).read().split("--- !")[1:]:
        if "Name:            LoopSpillReloadCopies" not in doc:
            continue
        func = re.search(r"Function:\s+(\S+)", doc).group(1)
        n = sum(int(x) for x in re.findall(
            r"Num(?:Folded)?(?:Spills|Reloads):\s+'(\d+)'", doc))
        result[func] = result.get(func, 0) + n
    return result


def compile_variant(cmd, asm, remarks):
    run(cmd + ["-o", asm, f"-pass-remarks-output={remarks}",
               "-pass-remarks-filter=regalloc"])
    return count_asm(asm), loop_spills(remarks)


def fused_ops(asm):
    """Number of fused multiply-add instructions in an assembly file (either target)."""
    return len(re.findall(r"^\tf(?:n?madd|n?msub)(?:\.s)?\s", open(asm).read(), re.M))


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--check", action="store_true")
    ap.add_argument("sources", nargs="*")
    args = ap.parse_args()
    sources = args.sources or sorted(glob.glob(os.path.join(ROOT, "bench/codegen/*.c")))
    trax_llc = os.path.join(args.build, "bin", "trax-llc")
    if not os.path.exists(trax_llc):
        sys.exit(f"compare.py: {trax_llc} not found (build target trax-llc)")

    rows, bad = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for src in sources:
            base = os.path.join(tmp, os.path.splitext(os.path.basename(src))[0])
            rv_ll = base + ".rv.ll"
            run([f"{LLVM_BIN}/clang", "--target=riscv32-unknown-elf", "-march=rv32imf",
                 "-mabi=ilp32f", "-O2", "-emit-llvm", "-S", src, "-o", rv_ll])
            trax_ll = base + ".trax.ll"
            open(trax_ll, "w").write(retarget(open(rv_ll).read()))
            rv_llc = [f"{LLVM_BIN}/llc", "-mtriple=riscv32", "-mattr=+m,+f", "-O2", rv_ll]
            rv, rv_loop = compile_variant(rv_llc, base + ".rv.s", base + ".rv.yaml")
            rn, rn_loop = compile_variant(rv_llc + ["--fp-contract=off"], base + ".rvn.s",
                                          base + ".rvn.yaml")
            if fused_ops(base + ".rvn.s"):
                sys.exit(f"compare.py: --fp-contract=off left fused multiply-adds in "
                         f"rv32imf's code for {src}")
            tx, tx_loop = compile_variant([trax_llc, "-O2", trax_ll], base + ".trax.s",
                                          base + ".trax.yaml")
            tf, tf_loop = compile_variant([trax_llc, "-O2", "-mattr=+fma", trax_ll],
                                          base + ".fma.s", base + ".fma.yaml")
            for f in rv:
                if f not in tx:
                    continue
                rows.append((os.path.basename(src), f, rn[f]["insns"], tx[f]["insns"],
                             rv[f]["insns"], tf[f]["insns"], rn[f]["spills"],
                             tx[f]["spills"], rn_loop.get(f, 0), tx_loop.get(f, 0),
                             rv_loop.get(f, 0), tf_loop.get(f, 0)))
                if (tx[f]["insns"] > rn[f]["insns"] or tf[f]["insns"] > rv[f]["insns"]
                        or tx_loop.get(f, 0) or tf_loop.get(f, 0)):
                    bad.append(f)

    print("| file | function | rv32imf no fma | TRaX | rv32imf | TRaX +fma | "
          "spill/reload insns rv32 / TRaX | "
          "in-loop spills+reloads rv32 no fma / TRaX / rv32 / TRaX +fma |")
    print("|---|---|---|---|---|---|---|---|")
    totals = [0, 0, 0, 0]
    for r in rows:
        totals = [t + v for t, v in zip(totals, r[2:6])]
        print(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]} | {r[5]} | {r[6]} / {r[7]} | "
              f"{r[8]} / {r[9]} / {r[10]} / {r[11]} |")
    print(f"| | **total** | {totals[0]} | {totals[1]} | {totals[2]} | {totals[3]} | | |")
    if args.check and bad:
        print(f"compare.py: TRaX needs more instructions than rv32imf (or spills in a "
              f"loop) for: {', '.join(bad)}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
