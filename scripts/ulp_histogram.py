#!/usr/bin/env python3
"""Plots the ulp-error histograms of TRaX's approximate special functions (frcpa, frsqrta,
fdiva) as measured through the simulator by tests/sim/FloatExactnessTest.cpp.

    scripts/ulp_histogram.py --build build [--out docs/images/ulp-histogram.png]

Runs trax-sim-tests' FloatExactness.ApproximateModeUlpHistograms with TRAX_ULP_HISTOGRAM_CSV
set, writes that CSV beside the PNG (name,bucket,count) and a bar chart of the share of results
per error bucket (log scale), one group of bars per instruction."""
import argparse
import csv
import os
import subprocess
import sys
import tempfile


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True, help="the build directory (bin/trax-sim-tests)")
    parser.add_argument("--out", default=os.path.join(os.path.dirname(__file__), "..", "docs",
                                                      "images", "ulp-histogram.png"))
    args = parser.parse_args()

    tests = os.path.join(args.build, "bin", "trax-sim-tests")
    if not os.access(tests, os.X_OK):
        sys.exit(f"{tests}: not found; build the trax-sim-tests target first")
    with tempfile.TemporaryDirectory() as tmp:
        data = os.path.join(tmp, "ulp.csv")
        env = dict(os.environ, TRAX_ULP_HISTOGRAM_CSV=data)
        result = subprocess.run(
            [tests, "--gtest_filter=FloatExactness.ApproximateModeUlpHistograms"],
            env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if result.returncode != 0:
            sys.stderr.write(result.stdout)
            sys.exit(f"{tests} failed with exit status {result.returncode}")
        with open(data) as f:
            rows = [(name, bucket, int(count)) for name, bucket, count in csv.reader(f)]

    names = list(dict.fromkeys(name for name, _, _ in rows))
    buckets = list(dict.fromkeys(bucket for _, bucket, _ in rows))
    counts = {(n, b): c for n, b, c in rows}
    out_csv = os.path.splitext(args.out)[0] + ".csv"
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(out_csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["instruction", "ulp_error", "count"])
        w.writerows(rows)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    shown = [n for n in names if sum(counts[(n, b)] for b in buckets) > 0]
    fig, ax = plt.subplots(figsize=(9, 5.5))
    width = 0.8 / len(shown)
    for k, name in enumerate(shown):
        total = sum(counts[(name, b)] for b in buckets)
        shares = [counts[(name, b)] / total for b in buckets]
        ax.bar([i + (k - (len(shown) - 1) / 2) * width for i in range(len(buckets))], shares,
               width, label=f"{name} ({total} results)")
    ax.set_xticks(range(len(buckets)))
    ax.set_xticklabels(buckets)
    ax.set_yscale("log")
    ax.set_xlabel("error against the correctly rounded result (ulp)")
    ax.set_ylabel("share of results")
    ax.set_title("TRaX approximate special functions, simulated (random finite inputs)")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out} and {out_csv}")


if __name__ == "__main__":
    main()
