#!/usr/bin/env python3
"""Runs a sample: its --host build (always) and its TRaX build on trax-sim (when given).

Checks the host run against the sample's expected.txt, and the simulated run against the
host run: the same stdout and the same image bytes (tolerance 0 unless expected.txt says
otherwise). Both runs use the same chip shape, so thread ids and output order agree.

expected.txt lines:
  stdout <text>            a line the program must print (exactly)
  pixel <x> <y> <r> <g> <b> the 8-bit colour at image column x, row y (row 0 = top), +-1
  distinct <n>             the image has at least n distinct colours
  tolerance <n>            the largest channel difference allowed between sim and host
  args <option...>         extra options for both runs
"""
import argparse
import os
import subprocess
import sys


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    # Header: P6 <w> <h> <max>, whitespace separated, then one whitespace byte.
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P6" or fields[3] != b"255":
        sys.exit(f"{path}: not an 8-bit binary PPM")
    width, height = int(fields[1]), int(fields[2])
    pixels = data[pos + 1:]
    if len(pixels) != width * height * 3:
        sys.exit(f"{path}: {len(pixels)} pixel bytes, expected {width * height * 3}")
    return width, height, pixels


def run(command, what):
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=300)
    if result.returncode != 0:
        sys.stderr.write(result.stderr.decode(errors="replace"))
        sys.exit(f"{what} failed with exit status {result.returncode}: {' '.join(command)}")
    return result.stdout.decode(errors="replace")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("sample")
    parser.add_argument("--host-program", required=True)
    parser.add_argument("--program", help="the TRaX executable")
    parser.add_argument("--sim", help="trax-sim")
    parser.add_argument("--work-dir", required=True)
    parser.add_argument("--expected", required=True)
    args = parser.parse_args()

    expectations = []
    with open(args.expected) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.strip() and not line.startswith("#"):
                key, _, rest = line.partition(" ")
                expectations.append((key, rest))
    extra = [a for key, rest in expectations if key == "args" for a in rest.split()]
    tolerance = max([int(rest) for key, rest in expectations if key == "tolerance"] + [0])
    chip = ["--tms", "2", "--tps", "4"]

    os.makedirs(args.work_dir, exist_ok=True)
    host_image = os.path.join(args.work_dir, "host.ppm")
    host_out = run([args.host_program] + chip + extra + ["-o", host_image], "host run")
    width, height, pixels = read_ppm(host_image)

    failures = []
    lines = host_out.splitlines()
    for key, rest in expectations:
        if key == "stdout" and rest not in lines:
            failures.append(f"host output lacks the line {rest!r}")
        elif key == "pixel":
            x, y, r, g, b = map(int, rest.split())
            k = 3 * (y * width + x)
            got = tuple(pixels[k:k + 3])
            if any(abs(p - q) > 1 for p, q in zip(got, (r, g, b))):
                failures.append(f"pixel ({x}, {y}) is {got}, expected {(r, g, b)}")
        elif key == "distinct":
            colours = {pixels[k:k + 3] for k in range(0, len(pixels), 3)}
            if len(colours) < int(rest):
                failures.append(f"{len(colours)} distinct colours, expected at least {rest}")
    if failures:
        sys.stderr.write(host_out)
        sys.exit(f"{args.sample} (host): " + "; ".join(failures))

    if args.program and args.sim:
        sim_image = os.path.join(args.work_dir, "sim.ppm")
        sim_out = run([args.sim, args.program, "-q"] + chip + extra + ["-o", sim_image],
                      "trax-sim run")
        if sim_out != host_out:
            sys.stderr.write("--- host\n" + host_out + "--- trax-sim\n" + sim_out)
            sys.exit(f"{args.sample}: trax-sim printed something else than the host build")
        sw, sh, sim_pixels = read_ppm(sim_image)
        if (sw, sh) != (width, height):
            sys.exit(f"{args.sample}: image sizes differ")
        diffs = [abs(p - q) for p, q in zip(pixels, sim_pixels)]
        worst = max(diffs) if diffs else 0
        if worst > tolerance:
            count = sum(1 for d in diffs if d > tolerance)
            sys.exit(f"{args.sample}: {count} channels differ by more than {tolerance} "
                     f"between trax-sim and host (largest difference {worst})")
        print(f"{args.sample}: trax-sim and host agree (largest channel difference {worst})")
    else:
        print(f"{args.sample}: host run checked (no TRaX build to compare)")


if __name__ == "__main__":
    main()
