"""Checks the TRaX tools against docs/isa.csv and docs/isa.md's encoding rules alone.

  isa_table.py gen ISA.csv OUT.s EXPECT     assembly for every row (plus field boundaries)
                                            and the words the table says they encode to
  isa_table.py check-encoding EXPECT FILE   trax-as --show-encoding output
  isa_table.py check-objdump EXPECT FILE    trax-objdump -d output (word and mnemonic)
  isa_table.py check-sim EXPECT FILE        trax-sim --disassemble output (word and text)
  isa_table.py printed FILE                 the printed assembly of --show-encoding output

The encoder here is written from the format table of docs/isa.md, independently of the
backend's TableGen files, so that a wrong field position on either side is caught.
"""
import csv
import re
import sys

SOFT = (["zero", "ra", "sp", "fp"] + ["a%d" % i for i in range(8)] +
        ["t%d" % i for i in range(24)] + ["s%d" % i for i in range(28)])
R_FAMILY = {"R", "R1", "RA", "RD", "RS", "RP", "R0"}


def encode(fmt, opcode, funct, f):
    """The word for field values f (missing fields are 0), per docs/isa.md."""
    rd, rs1, rs2, rs3 = (f.get(k, 0) for k in ("rd", "rs1", "rs2", "rs3"))
    imm = f.get("imm", f.get("target", 0))
    if fmt in R_FAMILY:
        return funct << 24 | rs2 << 18 | rs1 << 12 | rd << 6 | 0x01
    if fmt == "R4":
        return rs3 << 24 | rs2 << 18 | rs1 << 12 | rd << 6 | opcode
    if fmt in ("I", "IL", "ISH"):
        return (imm & 0x3FFF) << 18 | rs1 << 12 | rd << 6 | opcode
    if fmt == "S":
        return (imm & 0x3FFF) << 18 | rs1 << 12 | rs2 << 6 | opcode
    if fmt == "B":
        return (imm & 0x3FFF) << 18 | rs2 << 12 | rs1 << 6 | opcode
    if fmt in ("U", "J"):
        return (imm & 0xFFFFF) << 12 | rd << 6 | opcode
    raise SystemExit("isa_table: unknown format %s" % fmt)


def immediate(fmt, i):
    if fmt == "ISH":
        return (i * 7) % 31 + 1
    if fmt == "U":
        return (0x80000 + i * 977) & 0xFFFFF
    if fmt == "J":
        return -(200000 + i) if i % 2 else 300000 + i
    if fmt == "B":
        return -(5000 + i) if i % 2 else 3000 + i
    return -(1000 + i) if i % 2 else 4000 + i


def row_cases(row, i):
    """(fields, register spelling) cases for one table row: a typical one and boundaries."""
    fmt = row["format"]
    rd = 5 + i % 50
    base = {"rd": rd, "rs1": (rd + 3) % 64, "rs2": (rd + 7) % 64, "rs3": (rd + 11) % 64,
            "imm": immediate(fmt, i), "target": immediate(fmt, i)}
    cases = [(base, i % 2 == 1)]
    bounds = {"I": (-8192, 8191), "IL": (-8192, 8191), "S": (-8192, 8191), "B": (-8192, 8191),
              "ISH": (0, 31), "U": (0, 0xFFFFF), "J": (-524288, 524287)}.get(fmt)
    if bounds:
        for value in bounds:
            cases.append((dict(base, imm=value, target=value, rd=63, rs1=62, rs2=61), False))
    return cases


def generate(table, out_s, out_expect):
    lines = [".text", ".globl _start", "_start:"]
    expect = []
    with open(table, newline="") as f:
        for i, row in enumerate(csv.DictReader(f)):
            opcode = int(row["opcode"], 16)
            funct = int(row["funct"], 16) if row["funct"] else 0
            template = row["operands"]
            used = set(re.findall(r"\b(rd|rs1|rs2|rs3|imm|target)\b", template))
            for fields, numeric in row_cases(row, i):
                def spell(m, canonical):
                    name = m.group(1)
                    value = fields[name]
                    if name in ("imm", "target"):
                        return str(value)
                    return SOFT[value] if canonical or not numeric else "r%d" % value
                source = re.sub(r"\b(rd|rs1|rs2|rs3|imm|target)\b", lambda m: spell(m, False), template)
                canon = re.sub(r"\b(rd|rs1|rs2|rs3|imm|target)\b", lambda m: spell(m, True), template)
                word = encode(row["format"], opcode, funct, {k: fields[k] for k in used})
                lines.append(("  %s %s" % (row["mnemonic"], source)).rstrip())
                expect.append("%s|%s|%08x" % (row["mnemonic"], ("%s %s" % (row["mnemonic"], canon)).strip(), word))
    with open(out_s, "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(out_expect, "w") as f:
        f.write("\n".join(expect) + "\n")


def load_expect(path):
    with open(path) as f:
        return [line.rstrip("\n").split("|") for line in f if line.strip()]


def normalize(text):
    return re.sub(r"\s+", " ", re.sub(r"\s*,\s*", ", ", text.strip()))


def compare(expect, got, what, check_text):
    errors = []
    if len(got) != len(expect):
        errors.append("%s: %d instructions, expected %d" % (what, len(got), len(expect)))
    for (mnemonic, canon, word), (gword, gtext) in zip(expect, got):
        if gword != int(word, 16):
            errors.append("%s: %s: word %08x, the table says %s" % (what, canon, gword, word))
        elif check_text == "mnemonic" and gtext.split()[0] != mnemonic:
            errors.append("%s: %s: printed as '%s'" % (what, canon, gtext))
        elif check_text == "full" and normalize(gtext) != normalize(canon):
            errors.append("%s: %s: printed as '%s'" % (what, canon, gtext))
    for e in errors[:40]:
        print("isa_table: " + e, file=sys.stderr)
    if errors:
        raise SystemExit("isa_table: %d mismatches" % len(errors))
    print("isa_table: %s: %d instructions agree with the table" % (what, len(expect)))


def encodings(path):
    got = []
    for line in open(path):
        m = re.match(r"^\s*(.*?)\s*#\s*encoding:\s*\[(.*)\]", line)
        if m:
            b = [int(x, 16) for x in m.group(2).split(",")]
            got.append((b[0] | b[1] << 8 | b[2] << 16 | b[3] << 24, m.group(1)))
    return got


def main():
    cmd = sys.argv[1]
    if cmd == "gen":
        generate(*sys.argv[2:5])
    elif cmd == "check-encoding":
        compare(load_expect(sys.argv[2]), encodings(sys.argv[3]), "trax-as", "full")
    elif cmd == "printed":
        print(".text")
        for _, text in encodings(sys.argv[2]):
            print("  " + text)
    elif cmd == "check-objdump":
        got = []
        for line in open(sys.argv[3]):
            m = re.match(r"^\s*[0-9a-f]+:\s+([0-9a-f]{8})\s+(.*)$", line)
            if m:
                got.append((int(m.group(1), 16), m.group(2)))
        compare(load_expect(sys.argv[2]), got, "trax-objdump", "mnemonic")
    elif cmd == "check-sim":
        got = []
        for line in open(sys.argv[3]):
            m = re.match(r"^\s*[0-9a-f]+:\s+([0-9a-f]{8})\s+(.*)$", line)
            if m:
                got.append((int(m.group(1), 16), m.group(2)))
        compare(load_expect(sys.argv[2]), got, "trax-sim", "full")
    else:
        raise SystemExit("isa_table: unknown command " + cmd)


if __name__ == "__main__":
    main()
