#!/usr/bin/env python3
"""The sweep's smoke test (ctest accuracy-sweep-smoke): `sweep.py --quick` must write a CSV
with every column, metrics that agree with the images it wrote, a consistent Pareto front
and the plot, and the default (robust) point must meet the 60 dB goal."""
import argparse
import csv
import math
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import metrics  # noqa: E402
import sweep  # noqa: E402


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", required=True)
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--trax-sim", help="passed to sweep.py")
    args = parser.parse_args()
    extra = ["--trax-sim", args.trax_sim] if args.trax_sim else []
    result = subprocess.run([sys.executable, str(HERE / "sweep.py"), "--build", args.build,
                             "--quick", "--out", str(args.out), *extra], text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=600)
    print(result.stdout)
    failures = []
    if result.returncode != 0:
        failures.append(f"sweep.py --quick exited with {result.returncode}")
    with open(args.out / "accuracy.csv") as f:
        reader = csv.DictReader(f)
        header, rows = reader.fieldnames, list(reader)
    if header != sweep.COLUMNS:
        failures.append(f"CSV columns {header}, expected {sweep.COLUMNS}")
    if len(rows) != len(sweep.quick_points()):
        failures.append(f"{len(rows)} rows, expected {len(sweep.quick_points())}")
    for row in rows:
        if row["status"] != "ok":
            failures.append(f"{row['point']}: {row['status']}")
            continue
        if not (int(row["cycles"]) > 0 and float(row["frame_ms"]) > 0
                and int(row["instructions"]) > 0):
            failures.append(f"{row['point']}: no cycles, frame time or instructions")
        # The CSV's figures are those of the images the sweep kept.
        test = metrics.load_image(args.out / "images" / f"spheres.{row['point']}.exr")
        reference = metrics.load_image(args.out / "images" / "spheres.reference.spp1.depth1.exr")
        m = metrics.all_metrics(reference, test)
        for key in ("rmse", "psnr_db", "max_abs_error", "mean_flip"):
            got = float(row[key])
            if not (got == m[key] or math.isclose(got, m[key], rel_tol=1e-5, abs_tol=1e-12)):
                failures.append(f"{row['point']}: {key} {got} in the CSV, {m[key]} recomputed")
        if int(row["pixels_off_1_255"]) != m["pixels_off_1_255"]:
            failures.append(f"{row['point']}: pixels_off_1_255 disagrees")
    ok = [r for r in rows if r["status"] == "ok"]
    front = [r for r in ok if r["pareto"] == "yes"]
    if not front:
        failures.append("no point on the Pareto front")
    for r in front:
        for o in ok:
            if (float(o["frame_ms"]) < float(r["frame_ms"])
                    and float(o["rmse"]) < float(r["rmse"])):
                failures.append(f"{r['point']} is on the front but {o['point']} dominates it")
    default = next((r for r in ok if r["point"] == "default"), None)
    if default and float(default["psnr_db"]) < 60:
        failures.append(f"robust default: PSNR {default['psnr_db']} dB < 60 dB")
    for name in ("accuracy.png", "simulator.csv"):
        if not (args.out / name).is_file() or (args.out / name).stat().st_size == 0:
            failures.append(f"{name} not written")
    if failures:
        sys.exit("accuracy-sweep-smoke: " + "; ".join(failures))
    print("accuracy-sweep-smoke: OK")


if __name__ == "__main__":
    main()
