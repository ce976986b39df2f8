#!/usr/bin/env python3
"""What GLM costs on TRaX: the GLM sample against its twin on the runtime's own types.

  bench/codegen/glm_vs_native.py [--build DIR] [--check] [--max-ratio R] [--width W --height H]

samples/glm-raytracer/glm-raytracer.cpp (glm::vec3) and glm-raytracer-native.cpp
(trax::Vector, Point, Color: the same classes, scene and operations) are compiled as
trax-cc builds them (-O2) and run on trax-sim (2 TMs x 4 threads, 128 x 128 by default, as
their ctests) with --stats and --profile. Printed: each program's dynamic instruction count,
the ratio GLM / native, the instruction classes that differ, the instructions executed per
function (virtual intersect functions and the recursive trace stay functions; everything
else is inlined into them), and how far the two images are apart (the same scene, rounded
apart only where the libraries define normalize, division by a scalar and clamp
differently). --check fails when the ratio exceeds --max-ratio (default 1.05, the goal of
issue 15) or when more than 1% of the pixels differ.
"""
import argparse
import collections
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SAMPLE_DIR = os.path.join(ROOT, "samples", "glm-raytracer")
PROGRAMS = [("glm", "glm-raytracer.cpp"), ("native", "glm-raytracer-native.cpp")]
CHIP = ["--tms", "2", "--tps", "4"]


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"glm_vs_native.py: {' '.join(cmd)} failed:\n{r.stderr}")
    return r.stdout


def read_ppm(path):
    """(width, height, pixel bytes) of the binary PPM trax-sim writes (no comments)."""
    data = open(path, "rb").read()
    magic, width, height, maximum, pixels = data.split(maxsplit=4)
    if magic != b"P6" or maximum != b"255":
        sys.exit(f"glm_vs_native.py: {path}: not an 8-bit binary PPM")
    return int(width), int(height), pixels


def measure(bindir, source, tmp, name, size):
    exe = os.path.join(tmp, name)
    run([os.path.join(bindir, "trax-cc"), "-O2", os.path.join(SAMPLE_DIR, source), "-o", exe])
    stats, prof, image = exe + ".stats.json", exe + ".profile.json", exe + ".ppm"
    run([os.path.join(bindir, "trax-sim"), exe, "-q"] + CHIP + size +
        ["--stats", stats, "--profile", prof, "-o", image])
    totals = json.load(open(stats))
    functions = collections.Counter()
    for pc in json.load(open(prof))["pcs"]:
        functions[short_name(pc["function"])] += pc["instructions"]
    return totals["instructions"], totals["by_class"], functions, read_ppm(image)


def short_name(function):
    """`(anonymous namespace)::Sphere::intersect(...) const` -> `Sphere::intersect`."""
    return function.replace("(anonymous namespace)::", "").split("(")[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--max-ratio", type=float, default=1.05)
    ap.add_argument("--width", type=int)
    ap.add_argument("--height", type=int)
    args = ap.parse_args()
    bindir = os.path.join(os.path.abspath(args.build), "bin")
    size = (["--width", str(args.width)] if args.width else []) + \
           (["--height", str(args.height)] if args.height else [])

    with tempfile.TemporaryDirectory() as tmp:
        results = {name: measure(bindir, source, tmp, name, size) for name, source in PROGRAMS}
    (glm, glm_classes, glm_funcs, glm_image), (native, native_classes, native_funcs,
                                               native_image) = results["glm"], results["native"]
    ratio = glm / native

    print("| program | dynamic instructions |")
    print("|---|---|")
    print(f"| GLM (glm-raytracer.cpp) | {glm:,} |")
    print(f"| trax::Vector/Point/Color (glm-raytracer-native.cpp) | {native:,} |")
    print(f"| **GLM / native** | **{ratio:.4f}** ({100 * (ratio - 1):+.2f}%) |")
    print()
    print("| instruction class | GLM | native | difference |")
    print("|---|---|---|---|")
    for cls in sorted(set(glm_classes) | set(native_classes)):
        g, n = glm_classes.get(cls, 0), native_classes.get(cls, 0)
        if g != n:
            print(f"| {cls} | {g:,} | {n:,} | {g - n:+,} |")
    print()
    print("| function | GLM | native | difference |")
    print("|---|---|---|---|")
    names = sorted(set(glm_funcs) | set(native_funcs),
                   key=lambda f: -max(glm_funcs[f], native_funcs[f]))
    for f in names:
        print(f"| `{f}` | {glm_funcs[f]:,} | {native_funcs[f]:,} | "
              f"{glm_funcs[f] - native_funcs[f]:+,} |")

    (w, h, a), (w2, h2, b) = glm_image, native_image
    if (w, h) != (w2, h2):
        sys.exit("glm_vs_native.py: the two programs' images differ in size")
    differing = sum(1 for k in range(0, len(a), 3) if a[k:k + 3] != b[k:k + 3])
    worst = max(abs(p - q) for p, q in zip(a, b))
    print()
    print(f"images: {differing} of {w * h} pixels differ (largest channel difference {worst})")

    failures = []
    if ratio > args.max_ratio:
        failures.append(f"GLM needs {ratio:.4f} x the native instructions "
                        f"(more than {args.max_ratio})")
    if differing > 0.01 * w * h:
        failures.append(f"{differing} pixels differ: the programs no longer render the same "
                        "scene")
    if args.check and failures:
        sys.exit("glm_vs_native.py: " + "; ".join(failures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
