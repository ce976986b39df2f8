#!/usr/bin/env python3
"""Runs CornellNonFinite (the cornell sample's shading on degenerate input) for several
lights: the --host build always, the TRaX build on trax-sim when given. Each run must report
zero bad colours and frame-buffer words, and trax-sim must print what the host build prints."""
import argparse
import os
import re
import shutil
import subprocess
import sys

# Appended to the sample's Cornell box: each triangle breaks a naive normal or edge test.
DEGENERATE = """
g degenerate
usemtl white
v 300 300 300
v 300 300 300
v 300 300 300
f -3 -2 -1
v 100 100 300
v 200 200 300
v 300 300 300
f -3 -2 -1
v 1e-20 1e-20 10
v 2e-20 1e-20 10
v 1e-20 2e-20 10
f -3 -2 -1
v 50 100 400
v 450 100 400
v 450 100.00001 400
f -3 -2 -1
v -3e38 -3e38 500
v 3e38 -3e38 500
v 0 3e38 500
f -3 -2 -1
"""

# The sample's light; on the floor; at the box's corner vertex (a probe ray hits it exactly: the
# light is at the shaded point); at the zero-area triangle; at the eye.
LIGHTS = ["278 548 279.5", "150 0 400", "0 0 0", "300 300 300", "278 273 -800"]


def run(command):
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            timeout=300)
    if result.returncode != 0:
        sys.stderr.write(result.stderr.decode(errors="replace"))
        sys.exit(f"exit status {result.returncode}: {' '.join(command)}")
    return result.stdout.decode(errors="replace")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--host-program", required=True)
    parser.add_argument("--program", help="the TRaX executable")
    parser.add_argument("--sim", help="trax-sim")
    parser.add_argument("--sample-dir", required=True, help="samples/cornell")
    parser.add_argument("--work-dir", required=True)
    parser.add_argument("--size", type=int, default=33,
                        help="image width and height (odd: centre rays have zero components)")
    args = parser.parse_args()

    os.makedirs(args.work_dir, exist_ok=True)
    with open(os.path.join(args.sample_dir, "cornell.obj")) as f:
        box = f.read()
    with open(os.path.join(args.work_dir, "cornell.obj"), "w") as f:
        f.write(box + DEGENERATE)
    for name in ("cornell.mtl", "cornell.view"):
        shutil.copy(os.path.join(args.sample_dir, name), args.work_dir)
    chip = ["--tms", "2", "--tps", "2"]
    failures = []
    for k, light in enumerate(LIGHTS):
        light_file = os.path.join(args.work_dir, f"light{k}.light")
        with open(light_file, "w") as f:
            f.write(light + "\n")
        scene = ["--model", os.path.join(args.work_dir, "cornell.obj"),
                 "--view-file", os.path.join(args.work_dir, "cornell.view"),
                 "--light-file", light_file,
                 "--width", str(args.size), "--height", str(args.size)]
        image = os.path.join(args.work_dir, f"host{k}.ppm")
        host_out = run([args.host_program] + chip + scene + ["-o", image])
        print(f"light {light}: {host_out.strip()}".replace("\n", "; "))
        counts = re.findall(r"(\d+) non-finite", host_out)
        if len(counts) != 2:
            failures.append(f"light {light}: unexpected output {host_out!r}")
        elif any(int(c) for c in counts):
            failures.append(f"light {light}: {host_out.strip()}")
        if args.program and args.sim:
            sim_image = os.path.join(args.work_dir, f"sim{k}.ppm")
            sim_out = run([args.sim, args.program, "-q"] + chip + scene + ["-o", sim_image])
            if sim_out != host_out:
                failures.append(f"light {light}: trax-sim printed {sim_out!r}, host {host_out!r}")
    if failures:
        sys.exit("\n".join(failures))
    print("no NaN or infinity reached a colour or the frame buffer"
          + (" (host and trax-sim agree)" if args.program and args.sim else " (host only)"))


if __name__ == "__main__":
    main()
