"""Checks a trax-sim --profile FILE run against the simulator's own --stats.

usage: check_profile.py PROFILE.json STATS.json [--timing] [--hot-loop]
- FILE.folded parses: every line "frame;frame;... N" with N a positive integer, frames
  non-empty; the weights add up to the profile's total of its weight;
- the profile's instruction total equals the simulator's; in timing mode its cycle total is
  the non-halted thread-cycles (TMs x TPs x cycles - halted) of the statistics;
- per-function, per-pc and per-line self counts (plus pcs without a line) add up to the totals;
- --hot-loop (Inputs/hot.cpp): lines 6 (mix, inlined) and 11 (hot's loop) hold at least 95%
  of the weight, hot's total at least 95%, cold's less than 1%.
"""
import json
import re
import sys

profile_path, stats_path = sys.argv[1], sys.argv[2]
timing = "--timing" in sys.argv[3:]
hot_loop = "--hot-loop" in sys.argv[3:]
profile = json.load(open(profile_path))
stats = json.load(open(stats_path))
weight = profile["weight"]
assert weight == ("cycles" if timing else "instructions"), weight
totals = profile["totals"]

folded_sum = 0
line_re = re.compile(r"^([^ ;][^;]*(;[^;]+)*) ([1-9][0-9]*)$")
for n, line in enumerate(open(profile_path + ".folded"), 1):
    m = line_re.match(line.rstrip("\n"))
    assert m, "folded line %d does not parse: %r" % (n, line)
    assert all(f for f in m.group(1).split(";")), "empty frame on line %d" % n
    folded_sum += int(m.group(3))
assert folded_sum == totals[weight], (folded_sum, totals[weight])

assert totals["instructions"] == stats["instructions"], (totals, stats["instructions"])
if timing:
    chip = stats["chip"]
    thread_cycles = stats["tms"] * stats["tps"] * stats["cycles"]
    expected = thread_cycles - chip["stall_cycles"]["halted"]
    assert totals["cycles"] == expected, (totals["cycles"], expected)
    assert profile["chip_cycles"] == stats["cycles"]
    # The collector's thread-cycles per pc (gaps between a thread's issues) agree with the
    # timing engine's own accounting (PcProfile: issues + stall cycles charged to the pc).
    for r in profile["pcs"]:
        own = r["instructions"] + sum(r["stall_cycles"].values())
        assert r["cycles"] == own, (r["pc"], r["cycles"], own)

functions = sum(r["self"][weight] for r in profile["functions"])
assert functions == totals[weight], ("functions", functions, totals[weight])
pcs = sum(r[weight] for r in profile["pcs"])
assert pcs == totals[weight], ("pcs", pcs, totals[weight])
# Lines: every pc with a source line is in one line row.
lines = sum(r["self"][weight] for r in profile["lines"])
no_line = sum(r[weight] for r in profile["pcs"] if "file" not in r)
assert lines + no_line == totals[weight], ("lines", lines, no_line, totals[weight])
if hot_loop:
    w = totals[weight]
    hot_lines = {(r["file"].split("/")[-1], r["line"]): r for r in profile["lines"]}
    mix, loop = hot_lines[("hot.cpp", 6)], hot_lines[("hot.cpp", 11)]
    assert (mix["function"], loop["function"]) == ("mix", "hot"), (mix, loop)
    assert (mix["self"][weight] + loop["self"][weight]) * 100 >= 95 * w, (mix, loop, w)
    functions = {f["name"]: f for f in profile["functions"]}
    assert functions["hot"]["total"][weight] * 100 >= 95 * w
    assert functions["cold"]["total"][weight] * 100 < w
print("profile consistent: %d %s, %d folded stacks" % (
    totals[weight], weight, sum(1 for _ in open(profile_path + ".folded"))))
