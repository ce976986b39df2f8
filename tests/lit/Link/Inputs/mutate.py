"""Runs a tool on many byte-mutated copies of an object and fails if any run crashes,
hangs, or exits with a status other than 0 or 1 (a malformed input must give an error).

  mutate.py SEED COUNT INPUT SCRATCH -- TOOL ARGS...   ({} in ARGS is the mutated file)
"""
import random
import subprocess
import sys


def main():
    seed, count, source, scratch = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3], sys.argv[4]
    command = sys.argv[sys.argv.index("--") + 1:]
    data = open(source, "rb").read()
    rng = random.Random(seed)
    failures = 0
    for i in range(count):
        mutated = bytearray(data)
        kind = rng.randrange(3)
        if kind == 0:  # flip a few bytes anywhere (headers, tables, contents)
            for _ in range(rng.randint(1, 4)):
                mutated[rng.randrange(len(mutated))] = rng.randrange(256)
        elif kind == 1:  # truncate
            del mutated[rng.randrange(len(mutated)):]
        else:  # overwrite one 32-bit field of the ELF or section headers with an extreme value
            at = rng.randrange(0, max(1, len(mutated) - 4)) & ~3
            mutated[at:at + 4] = rng.choice([b"\xff\xff\xff\xff", b"\x00\x00\x00\x80", b"\x01\x00\x00\x00"])
        with open(scratch, "wb") as f:
            f.write(mutated)
        args = [a.replace("{}", scratch) for a in command]
        try:
            result = subprocess.run(args, capture_output=True, timeout=10)
        except subprocess.TimeoutExpired:
            print("mutate: case %d: %s hung" % (i, args[0]), file=sys.stderr)
            failures += 1
            continue
        if result.returncode not in (0, 1):
            print("mutate: case %d (kind %d): %s exited with %d\n%s" % (
                i, kind, args[0], result.returncode, result.stderr.decode(errors="replace")[-500:]),
                file=sys.stderr)
            open(scratch + ".crash%d" % i, "wb").write(mutated)
            failures += 1
        elif result.returncode == 1 and b"error:" not in result.stderr:
            print("mutate: case %d: exit 1 without an error message" % i, file=sys.stderr)
            failures += 1
    print("mutate: %d cases, %d failures" % (count, failures))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
