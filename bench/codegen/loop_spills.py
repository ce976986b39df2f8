#!/usr/bin/env python3
"""Spill code inside the loops of the samples, as the register allocator reports it.

  bench/codegen/loop_spills.py [--build DIR] [--check] [--llc-arg ARG ...] [sample ...]

Each sample (default: all five) is compiled as trax-cc builds it (-O2, whole program)
with -g, to the linked program's IR (trax-cc -emit-llvm); trax-llc -O2 compiles that with
the allocator's remarks (-pass-remarks-output, filter regalloc). Every loop has one
LoopSpillReloadCopies remark, located at its header's source line, counting the spills,
reloads and copies in its blocks and in its subloops'; a loop with none of the three has
no remark. The table lists the loops of the sample and the runtime headers (the runtime
library's helpers, compiled without -g, have no location and are left out).

The loops that hold the ray tests are checked: those headed in trax/rt/bvh.hpp (the BVH
traversal with its box tests, the leaf loop with its triangle tests, the stack pop), and
in a sample without a BVH every loop but the pixel loop (trax/rt/pixels.hpp). With
--check the script fails when a checked loop spills or reloads. --llc-arg passes an
option to trax-llc (e.g. -trax-split-around-loops=false, to see what the allocator does
alone).
"""
import argparse
import os
import re
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sample_ir import ROOT, SAMPLES, program_ir, run  # noqa: E402


def loop_remarks(path):
    """(file, line, function, spills, reloads, copies) of every loop remark."""
    loops = []
    for doc in open(path).read().split("\n--- ")[1:]:
        if "Name:            LoopSpillReloadCopies" not in doc:
            continue
        loc = re.search(r"DebugLoc:\s*\{ File: '([^']*)',\s*Line: (\d+)", doc)
        func = re.search(r"Function:\s*(\S+)", doc)
        nums = dict(re.findall(r"- (Num\w+):\s*'(\d+)'", doc))
        loops.append((loc.group(1) if loc else "?", int(loc.group(2)) if loc else 0,
                      func.group(1) if func else "?", int(nums.get("NumSpills", 0)),
                      int(nums.get("NumReloads", 0)), int(nums.get("NumVRCopies", 0))))
    return loops


def checked(loops):
    """Which loops hold the ray tests (see the module text)."""
    bvh = [l[0].endswith("trax/rt/bvh.hpp") for l in loops]
    if any(bvh):
        return bvh
    return [not l[0].endswith("trax/rt/pixels.hpp") for l in loops]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--check", action="store_true",
                    help="fail when a loop holding the ray tests spills or reloads")
    ap.add_argument("--llc-arg", action="append", default=[],
                    help="an extra trax-llc option (repeatable)")
    ap.add_argument("samples", nargs="*")
    args = ap.parse_args()
    bindir = os.path.join(os.path.abspath(args.build), "bin")
    failures = []
    print("| sample | loop header | spills | reloads | copies | checked |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.samples or SAMPLES:
            ir = os.path.join(tmp, name + ".ll")
            remarks = os.path.join(tmp, name + ".yaml")
            program_ir(bindir, name, ir, "loop_spills.py", debug=True)
            run([f"{bindir}/trax-llc", "-O2", ir, "-o", os.devnull,
                 "-pass-remarks-output=" + remarks, "-pass-remarks-filter=regalloc"]
                + args.llc_arg, "loop_spills.py")
            loops = [l for l in loop_remarks(remarks) if l[0] != "?"]
            for (file, line, func, spills, reloads, copies), check in zip(loops,
                                                                      checked(loops)):
                where = f"{os.path.relpath(file, ROOT)}:{line}"
                print(f"| {name} | `{where}` | {spills} | {reloads} | {copies} | "
                      f"{'yes' if check else ''} |")
                if check and spills + reloads:
                    failures.append(f"{name}: {where}: {spills} spills, {reloads} reloads")
    for f in failures:
        print(f"loop_spills.py: spill code in a loop holding the ray tests: {f}",
              file=sys.stderr)
    return 1 if args.check and failures else 0


if __name__ == "__main__":
    sys.exit(main())
