#!/usr/bin/env python3
"""Dynamic instruction counts and spills per source function of the samples, on trax-sim.

  bench/codegen/samples.py [--build DIR] [--top N] [--ir DIR] [--llc PATH] [sample ...]

Each sample (default: mandelbrot spheres spheres-many cornell pathtracer) is compiled as
trax-cc builds it (-O2, whole program) but with -g, to the linked program's IR
(trax-cc -emit-llvm); trax-llc -O2 turns that IR into assembly (whose comments mark the
register allocator's spills and reloads) and into the object that trax-ld links, so the
assembly and the executable are the same instructions in the same order. The program runs
on trax-sim at the size its ctest uses (samples/<name>/expected.txt `args`, 2 TMs x 4
threads) with --profile; each executed pc is charged to its innermost source function
(inlined functions count as functions). Per function it prints the instructions executed,
the spill/reload instructions in its code and how many of them executed. The executable's
total is printed beside the total of the sample as ctest builds it (no -g), which may
differ slightly (trax-cc's own code generation and the -g prologue CFI).
"""
import argparse
import collections
import functools
import json
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sample_ir  # noqa: E402
from sample_ir import ROOT, SAMPLES  # noqa: E402

TEXT_BASE = 0x1000  # docs/isa.md: trax-ld places .text here
CHIP = ["--tms", "2", "--tps", "4"]
run = functools.partial(sample_ir.run, script="samples.py")


def sample_args(name):
    args = []
    for line in open(os.path.join(ROOT, "samples", name, "expected.txt")):
        if line.startswith("args "):
            args += line.split()[1:]
    return args


def asm_instructions(path):
    """The .text instructions of a trax-llc assembly file in order: (function, spill?)."""
    insns, func, in_text = [], None, True
    for line in open(path, errors="replace"):  # .ascii data may not be UTF-8
        if re.match(r"^\t\.(text|section\s+\.text)", line):
            in_text = True
        elif re.match(r"^\t\.(data|bss|section)", line):
            in_text = False
        m = re.match(r"^([A-Za-z_][\w.$]*):", line)
        if m and not m.group(1).startswith(".L"):
            func = m.group(1)
        if in_text and re.match(r"^\t[a-z]", line) and not line.startswith("\t."):
            insns.append(("Folded Spill" in line or "Folded Reload" in line, line.split()[0]))
    return insns


def profile_sample(name, build, tmp, ir_dir, llc):
    bindir = os.path.join(build, "bin")
    base = os.path.join(tmp, name)
    ir = os.path.join(ir_dir or tmp, name + ".ll")
    if not (ir_dir and os.path.exists(ir)):
        sample_ir.program_ir(bindir, name, ir, "samples.py", debug=True)
    llc = llc or f"{bindir}/trax-llc"
    run([llc, "-O2", ir, "-o", base + ".s"])
    run([llc, "-O2", "-filetype=obj", ir, "-o", base + ".o"])
    run([f"{bindir}/trax-ld", "-o", base + ".elf", base + ".o"])
    insns = asm_instructions(base + ".s")
    # The object's .text is the only one, so instruction i is at TEXT_BASE + 4 i: check
    # the mnemonics against the linked executable's disassembly.
    dis = [l.split()[2] for l in run([f"{bindir}/trax-objdump", "-d", base + ".elf"])
           .splitlines() if re.match(r"^\s+[0-9a-f]+:\s+[0-9a-f]{8}\s", l)]
    if len(dis) != len(insns):
        sys.exit(f"samples.py: {name}: {len(insns)} assembly instructions but "
                 f"{len(dis)} in the executable")
    cwd = os.path.join(ROOT, "samples", name)
    prof = base + ".json"
    run([f"{bindir}/trax-sim", base + ".elf", "-q"] + CHIP + sample_args(name) +
        ["-o", base + ".ppm", "--profile", prof], cwd=cwd)
    stats = json.load(open(prof))
    funcs = collections.defaultdict(lambda: [0, 0, 0])  # executed, spills, spills executed
    seen = set()
    for p in stats["pcs"]:
        i = (int(p["pc"], 16) - TEXT_BASE) // 4
        f = funcs[p["function"]]
        f[0] += p["instructions"]
        if 0 <= i < len(insns) and insns[i][0]:
            f[2] += p["instructions"]
    # Static spills per function need the function of every pc, executed or not: the
    # profile only lists executed ones, so spill code that never ran is "(not executed)".
    executed = {(int(p["pc"], 16) - TEXT_BASE) // 4: p["function"] for p in stats["pcs"]}
    for i, (spill, _) in enumerate(insns):
        if spill:
            funcs[executed.get(i, "(not executed)")][1] += 1
    plain = None
    if os.path.exists(os.path.join(build, "samples", "bin", name)):
        run([f"{bindir}/trax-sim", os.path.join(build, "samples", "bin", name), "-q",
             "--stats", base + ".stats.json"] + CHIP + sample_args(name) +
            ["-o", base + ".plain.ppm"], cwd=cwd)
        m = re.search(r'"instructions"\s*:\s*(\d+)', open(base + ".stats.json").read())
        plain = int(m.group(1)) if m else None
    return stats["totals"]["instructions"], plain, funcs


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--top", type=int, default=8, help="functions shown per sample")
    ap.add_argument("--ir", help="keep the programs' IR in this directory and reuse it "
                    "(to compare two backends on the same IR)")
    ap.add_argument("--llc", help="the trax-llc to use (default: the build's)")
    ap.add_argument("samples", nargs="*")
    args = ap.parse_args()
    args.build = os.path.abspath(args.build)
    print("| sample | function | instructions executed | share | spill/reload insns "
          "| spill/reload executed |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.samples or SAMPLES:
            total, plain, funcs = profile_sample(name, args.build, tmp, args.ir, args.llc)
            rows = sorted(funcs.items(), key=lambda kv: -kv[1][0])
            shown = rows[:args.top] + [r for r in rows[args.top:] if r[1][1]]
            for fname, (n, spills, dyn) in shown:
                print(f"| {name} | `{fname}` | {n:,} | {100.0 * n / total:.1f}% | "
                      f"{spills} | {dyn:,} |")
            rest = sum(v[0] for k, v in rows if (k, v) not in shown)
            if rest:
                print(f"| {name} | (other functions) | {rest:,} | "
                      f"{100.0 * rest / total:.1f}% | | |")
            spills = sum(v[1] for v in funcs.values())
            dyn = sum(v[2] for v in funcs.values())
            note = f" (ctest build: {plain:,})" if plain else ""
            print(f"| {name} | **total**{note} | {total:,} | | {spills} | {dyn:,} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
