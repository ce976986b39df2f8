"""Checks the backend's compiled scheduling model against the simulator's default chip.

  sched_latency.py asm ISA.csv                      one instruction per table row
  sched_latency.py check ISA.csv CONFIG MCA-OUTPUT  every row's latency as llvm-mca reports
                                                    it equals its unit's in CONFIG

CONFIG is configs/default.config (tests/timing/ConfigTest.cpp checks that it is trax-sim's
built-in default). Its unit lines give the functional units' latencies; the local store is
`LOCAL`, the global-register unit `ATOMIC`, and a global-memory access an L1 hit (`L1`).
"""
import csv
import re
import sys

REGS = {"rd": "a0", "rs1": "a1", "rs2": "a2", "rs3": "a3"}


def rows(table):
    return list(csv.DictReader(open(table)))


def instruction(row):
    operands = row["operands"]
    for field, reg in REGS.items():
        operands = re.sub(r"\b%s\b" % field, reg, operands)
    operands = re.sub(r"\b(imm|target)\b", "1", operands)
    return (row["mnemonic"] + " " + operands).strip()


def unit_latencies(config):
    latency = {}
    for line in open(config):
        words = line.split("#", 1)[0].split()
        if len(words) >= 2 and words[0].isupper():
            latency.setdefault(words[0], int(words[1]))
    latency["GLOBAL"] = latency["L1"]
    return latency


def mca_latencies(path):
    """(mnemonic, latency) per line of llvm-mca's instruction-info table, in order."""
    result, inside = [], False
    for line in open(path):
        if line.startswith("[1]    [2]"):
            inside = True
            continue
        if inside:
            words = line.split()
            if not words:
                break
            rest = [w for w in words[3:] if w not in ("*", "U")]
            result.append((rest[0], int(words[1])))
    return result


def main():
    if sys.argv[1] == "asm":
        for row in rows(sys.argv[2]):
            print(instruction(row))
        return
    table, config, mca = sys.argv[2:5]
    want = unit_latencies(config)
    got = mca_latencies(mca)
    table_rows = rows(table)
    if len(got) != len(table_rows):
        sys.exit("sched_latency: llvm-mca lists %d instructions, the table has %d" %
                 (len(got), len(table_rows)))
    bad = 0
    for row, (mnemonic, latency) in zip(table_rows, got):
        unit = row["unit"]
        if mnemonic != row["mnemonic"]:
            sys.exit("sched_latency: llvm-mca lists %s where the table has %s" %
                     (mnemonic, row["mnemonic"]))
        if unit not in want:
            print("sched_latency: %s: unit %s is not in %s" % (mnemonic, unit, config))
            bad += 1
        elif latency != want[unit]:
            print("sched_latency: %s: the scheduling model says %d cycles, the default chip's %s %d"
                  % (mnemonic, latency, unit, want[unit]))
            bad += 1
        elif int(row["latency"]) != latency:
            print("sched_latency: %s: the table says %s cycles, the scheduling model %d"
                  % (mnemonic, row["latency"], latency))
            bad += 1
    if bad:
        sys.exit(1)
    print("sched_latency: %d instructions, every latency the default chip's" % len(got))


if __name__ == "__main__":
    main()
