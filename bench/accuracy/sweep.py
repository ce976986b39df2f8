#!/usr/bin/env python3
"""Run time against image error for the ray-tracing samples (docs/accuracy.md).

For every ray-tracing sample, builds the double-precision reference (`trax-cc --reference`)
and, one factor at a time around the default (-O2, robust intersections, ulp offsets, exact
special functions, no FMA, the default chip), TRaX builds that change one setting: -O level,
-ffast-math, -fapprox-special, -mfma, textbook intersections, epsilon offsets, chip
configurations, plus the combinations that matter (all speed tricks at once; fully textbook)
and, for the path tracer, samples per pixel and ray depth. Each point runs on trax-sim
--timing; its frame-buffer floats (EXR) are compared with the reference rendered with the
same scene settings.

Writes <out>/accuracy.csv (one row per point), <out>/simulator.csv (functional against
cycle-level host seconds) and <out>/accuracy.png (frame time against error, Pareto front
marked).

    bench/accuracy/sweep.py --build build            # the full sweep (minutes)
    bench/accuracy/sweep.py --build build --quick    # 3 points of one small sample
    bench/accuracy/sweep.py --build build --goal     # the default point of every sample:
                                                     # exit 1 if a PSNR is below 60 dB
"""
import argparse
import csv
import dataclasses
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import metrics  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
SAMPLES = REPO / "samples"
CONFIGS = REPO / "configs"
CORNELL = ["--model", "../cornell/cornell.obj", "--view-file", "../cornell/cornell.view"]

# The chip every point runs on (32 threads), and the host run's shape.
CHIP = ["--tms", "4", "--tps", "8"]
HOST_CHIP = ["--tms", "1", "--tps", "2"]
# Runs of each simulator mode for simulator.csv (the best counts).
SIM_REPEATS = 3

# The goal (docs/accuracy.md): in robust mode every sample's PSNR against its double
# reference is at least this.
GOAL_PSNR_DB = 60.0

# The path tracer's converged reference (double, all 64 Hammersley points, deep paths): what
# fewer samples or shorter paths cost, beside the float-against-double error.
CONVERGED_SPP, CONVERGED_DEPTH = 64, 8


@dataclasses.dataclass(frozen=True)
class Sample:
    name: str
    scene: tuple  # scene options, relative to samples/<name>
    width: int
    height: int
    spp: int = 1
    depth: int = 1
    path_traced: bool = False


RAY_TRACING_SAMPLES = [
    Sample("spheres", (), 64, 64),
    Sample("spheres-many", (), 64, 64),
    Sample("cornell", tuple(CORNELL + ["--light-file", "../cornell/cornell.light"]), 64, 64),
    Sample("pathtracer", tuple(CORNELL + ["--light-file", "pathtracer.light"]), 32, 32,
           spp=4, depth=3, path_traced=True),
]


@dataclasses.dataclass(frozen=True)
class Point:
    name: str
    opt: str = "-O2"
    flags: tuple = ()  # trax-cc flags besides -O
    variant: str = "robust"
    offset: str = "ulp"
    config: str = "default"
    spp: int = 0  # 0: the sample's own
    depth: int = 0

    def compile_flags(self):
        flags = [self.opt, *self.flags]
        if self.variant != "robust":
            flags.append(f"-DTRAX_RT_VARIANT={self.variant}")
        if self.offset != "ulp":
            flags.append(f"-DTRAX_RT_OFFSET={self.offset}")
        return flags


def sweep_points(sample):
    points = [
        Point("default"),
        Point("-O0", opt="-O0"),
        Point("-O1", opt="-O1"),
        Point("-O3", opt="-O3"),
        Point("fast-math", flags=("-ffast-math",)),
        Point("approx-special", flags=("-fapprox-special",)),
        Point("fma", flags=("-mfma",)),
        Point("all-tricks", opt="-O3", flags=("-ffast-math", "-fapprox-special", "-mfma")),
        Point("textbook", variant="textbook"),
        Point("epsilon-offset", offset="epsilon"),
        Point("textbook+epsilon", variant="textbook", offset="epsilon"),
        Point("chip-course", config="course"),
        Point("chip-flat-memory", config="flat-memory"),
    ]
    if sample.path_traced:
        points += path_knob_points()
    return points


def path_knob_points():
    """The path tracer's samples per pixel and ray depth, which change the image itself."""
    return [Point(f"spp{s}", spp=s) for s in (1, 16)] + \
        [Point(f"depth{d}", depth=d) for d in (1, 2, 5)]


def quick_points():
    return [Point("default"), Point("textbook+epsilon", variant="textbook", offset="epsilon"),
            Point("all-tricks", opt="-O3", flags=("-ffast-math", "-fapprox-special", "-mfma"))]


class Runner:
    def __init__(self, build, out, verbose, trax_sim=None):
        self.trax_cc = build / "bin" / "trax-cc"
        self.trax_sim = trax_sim or build / "bin" / "trax-sim"
        for tool in (self.trax_cc, self.trax_sim):
            if not os.access(tool, os.X_OK):
                sys.exit(f"sweep: {tool} is missing (build trax-cc and trax-sim first)")
        self.out = out
        self.verbose = verbose
        self.programs = {}
        self.references = {}

    def run(self, command, cwd=None, what="command"):
        if self.verbose:
            print("+", " ".join(map(str, command)), file=sys.stderr)
        start = time.monotonic()
        result = subprocess.run([str(c) for c in command], cwd=cwd, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True, timeout=900)
        seconds = time.monotonic() - start
        if result.returncode != 0:
            raise RuntimeError(f"{what} failed (exit {result.returncode}): "
                               f"{' '.join(map(str, command))}\n{result.stderr.strip()}")
        return seconds

    def program(self, sample, flags, reference=False):
        key = (sample.name, tuple(flags), reference)
        if key not in self.programs:
            tag = "reference" if reference else "-".join(f.lstrip("-").replace("=", "_")
                                                           for f in flags)
            path = self.out / "programs" / f"{sample.name}.{tag}"
            path.parent.mkdir(parents=True, exist_ok=True)
            source = SAMPLES / sample.name / f"{sample.name}.cpp"
            mode = ["--reference"] if reference else []
            self.run([self.trax_cc, *mode, *flags, source, "-o", path],
                     what=f"trax-cc {sample.name}")
            self.programs[key] = path
        return self.programs[key]

    def scene_args(self, sample, spp, depth):
        args = list(sample.scene) + ["--width", str(sample.width), "--height", str(sample.height)]
        if sample.path_traced:
            args += ["--num-samples", str(spp), "--ray-depth", str(depth)]
        return args

    def reference(self, sample, spp, depth):
        key = (sample.name, spp, depth)
        if key not in self.references:
            program = self.program(sample, ["-O2"], reference=True)
            image = self.out / "images" / f"{sample.name}.reference.spp{spp}.depth{depth}.exr"
            image.parent.mkdir(parents=True, exist_ok=True)
            self.run([program, *HOST_CHIP, *self.scene_args(sample, spp, depth), "-o", image],
                     cwd=SAMPLES / sample.name, what=f"{sample.name} reference")
            self.references[key] = metrics.load_image(image)
        return self.references[key]

    def simulate(self, sample, point, program, timing=True):
        spp, depth = point.spp or sample.spp, point.depth or sample.depth
        stem = f"{sample.name}.{point.name}" + ("" if timing else ".functional")
        image = self.out / "images" / f"{stem}.exr"
        stats = self.out / "stats" / f"{stem}.json"
        for directory in (image.parent, stats.parent):
            directory.mkdir(parents=True, exist_ok=True)
        command = [self.trax_sim, program, "-q", *CHIP, *self.scene_args(sample, spp, depth),
                   "-o", image, "--stats", stats]
        if "-mfma" in point.flags:
            command.append("--fma")
        if timing:
            command.append("--timing")
            if point.config != "default":
                command += ["--config-file", CONFIGS / f"{point.config}.config"]
        wall = self.run(command, cwd=SAMPLES / sample.name, what=f"trax-sim {stem}")
        with open(stats) as f:
            return json.load(f), metrics.load_image(image), wall


COLUMNS = ["sample", "point", "opt", "flags", "variant", "offset", "config", "width", "height",
           "spp", "depth", "status", "instructions", "cycles", "frame_ms", "host_seconds",
           "sim_wall_seconds", "rmse", "psnr_db", "max_abs_error", "pixels_off_1_255",
           "nonfinite", "mean_flip", "rmse_converged", "psnr_converged_db", "pareto",
           "pareto_converged"]
SIM_COLUMNS = ["sample", "instructions", "cycles", "functional_host_seconds",
               "timing_host_seconds", "timing_over_functional"]


def measure(runner, sample, point, with_flip, converged=True):
    spp, depth = point.spp or sample.spp, point.depth or sample.depth
    row = {"sample": sample.name, "point": point.name, "opt": point.opt,
           "flags": " ".join(point.flags), "variant": point.variant, "offset": point.offset,
           "config": point.config, "width": sample.width, "height": sample.height,
           "spp": spp if sample.path_traced else "", "depth": depth if sample.path_traced else ""}
    try:
        program = runner.program(sample, point.compile_flags())
        stats, image, wall = runner.simulate(sample, point, program)
        reference = runner.reference(sample, spp, depth)
        row.update(metrics.all_metrics(reference, image, with_flip))
        if sample.path_traced and converged:
            ideal = runner.reference(sample, CONVERGED_SPP, CONVERGED_DEPTH)
            row.update(rmse_converged=metrics.rmse(ideal, image),
                       psnr_converged_db=metrics.psnr(ideal, image))
        row.update(status="ok", instructions=stats["instructions"], cycles=stats["cycles"],
                   frame_ms=1e3 * stats["frame_seconds"], host_seconds=stats["host"]["seconds"],
                   sim_wall_seconds=wall)
    except (RuntimeError, subprocess.TimeoutExpired, KeyError, ValueError) as e:
        row["status"] = "failed: " + str(e).splitlines()[0]
        print(f"sweep: {sample.name} {point.name}: {e}", file=sys.stderr)
    return row


def same_image(row):
    """Points that render the sample's default image (same scene settings) on the default
    chip: the compile modes and formula variants, whose front the CSV marks. Chip
    configurations change only the frame time; samples per pixel and depth change the image
    itself (their trade-off is the converged panel's)."""
    knobs = {p.name for p in path_knob_points()}
    return row["config"] == "default" and row["point"] not in knobs


def mark_pareto(rows, key="rmse", column="pareto", eligible=same_image):
    """A point is on its sample's front when no other point is as fast and as accurate and
    strictly better in one of the two (frame time, error `key`)."""
    for row in rows:
        row[column] = ""
    ok = [r for r in rows if r["status"] == "ok" and eligible(r)
          and isinstance(r.get(key), float) and not math.isnan(r[key])]
    for r in ok:
        dominated = any(o is not r and o["sample"] == r["sample"]
                        and o["frame_ms"] <= r["frame_ms"] and o[key] <= r[key]
                        and (o["frame_ms"] < r["frame_ms"] or o[key] < r[key])
                        for o in ok)
        r[column] = "no" if dominated else "yes"


def default_chip(row):
    return row["config"] == "default"


def plot(rows, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    # One panel per sample (error against the same-settings double reference), and one for
    # the path tracer against its converged reference.
    panels = [(name, "rmse") for name in dict.fromkeys(r["sample"] for r in rows)]
    panels += [(name, "rmse_converged") for name in
               dict.fromkeys(r["sample"] for r in rows
                             if isinstance(r.get("rmse_converged"), float))]
    columns = min(2, len(panels))
    lines = math.ceil(len(panels) / columns)
    fig, axes = plt.subplots(lines, columns, figsize=(7 * columns, 4.8 * lines), squeeze=False)
    for ax, (name, key) in zip(axes.flat, panels):
        column = "pareto" if key == "rmse" else "pareto_converged"
        ok = [dict(r, rmse=r[key], pareto=r.get(column, ""))
              for r in rows if r["sample"] == name and r["status"] == "ok"
              and isinstance(r.get(key), float)]
        # RMSE 0 (bit-identical to the reference) cannot go on a log axis: draw it at the
        # floor, labelled.
        positive = [r["rmse"] for r in ok if r["rmse"] > 0]
        floor = min(positive) / 10 if positive else 1e-9
        def y(r):
            return r["rmse"] if r["rmse"] > 0 else floor
        ax.scatter([r["frame_ms"] for r in ok], [y(r) for r in ok], s=18, label="sweep point",
                   c=["tab:blue" if default_chip(r) else "tab:green" for r in ok])
        front = sorted((r for r in ok if r["pareto"] == "yes"), key=lambda r: r["frame_ms"])
        ax.plot([r["frame_ms"] for r in front], [y(r) for r in front], "o-", color="tab:red",
                mfc="none", ms=9, label="Pareto front")
        for r in ok:
            ax.annotate(r["point"], (r["frame_ms"], y(r)), fontsize=6, xytext=(3, 3),
                        textcoords="offset points")
        if key == "rmse":
            ax.axhline(1e-3, color="grey", ls=":", lw=1, label="60 dB (RMSE 1e-3)")
        if not ok:
            continue
        ax.set_yscale("log")
        ax.set_xscale("log")  # -O0 is 8x slower than the rest
        ax.set_xlabel("frame time at the clock (ms); green: other chip configurations")
        converged = f"converged ({CONVERGED_SPP} spp, depth {CONVERGED_DEPTH}) " \
            if key != "rmse" else ""
        ax.set_ylabel(f"RMSE against the {converged}double reference")
        size = f"{ok[0]['width']}x{ok[0]['height']}" if ok else ""
        ax.set_title(f"{name} {size}" + (" (converged reference)" if converged else ""))
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def finish(rows, csv_path):
    """Marks the fronts, writes the CSV and the plot beside it (accuracy.png)."""
    mark_pareto(rows)
    mark_pareto(rows, key="rmse_converged", column="pareto_converged", eligible=default_chip)
    write_csv(csv_path, COLUMNS, rows)
    plot(rows, csv_path.parent / "accuracy.png")


def read_csv(path):
    """accuracy.csv back as rows with numbers (for --replot)."""
    rows = []
    with open(path) as f:
        for row in csv.DictReader(f):
            for k, v in row.items():
                if k in ("frame_ms", "rmse", "psnr_db", "max_abs_error", "mean_flip",
                         "host_seconds", "sim_wall_seconds", "rmse_converged",
                         "psnr_converged_db") and v != "":
                    row[k] = float(v)
            rows.append(row)
    return rows


def write_csv(path, columns, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v)
                             for k, v in row.items()})


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", type=Path, help="the build directory")
    parser.add_argument("--replot", type=Path, metavar="CSV",
                        help="re-mark the fronts of an accuracy.csv and redraw its plot")
    parser.add_argument("--out", type=Path, help="output directory (default <build>/bench/accuracy)")
    parser.add_argument("--quick", action="store_true",
                        help="3 points of spheres at 16 x 16 (the ctest smoke test)")
    parser.add_argument("--goal", action="store_true",
                        help=f"only the default point of each sample; fail below {GOAL_PSNR_DB} dB")
    parser.add_argument("--samples", nargs="+", help="only these samples")
    parser.add_argument("--no-flip", action="store_true", help="skip mean FLIP")
    parser.add_argument("--trax-sim", type=Path, help="trax-sim to use (default <build>/bin)")
    parser.add_argument("-v", "--verbose", action="store_true")
    args = parser.parse_args()

    if not args.build and not args.replot:
        parser.error("--build is required")
    if args.replot:
        finish(read_csv(args.replot), args.replot.resolve())
        print(f"sweep: re-marked {args.replot}, drew {args.replot.resolve().parent / 'accuracy.png'}")
        return 0
    build = args.build.resolve()
    out = (args.out or build / "bench" / "accuracy").resolve()
    out.mkdir(parents=True, exist_ok=True)
    runner = Runner(build, out, args.verbose, args.trax_sim)

    if args.quick:
        plan = [(dataclasses.replace(RAY_TRACING_SAMPLES[0], width=16, height=16), quick_points())]
    else:
        chosen = [s for s in RAY_TRACING_SAMPLES if not args.samples or s.name in args.samples]
        plan = [(s, [Point("default")] if args.goal else sweep_points(s)) for s in chosen]

    start = time.monotonic()
    rows, sim_rows = [], []
    for sample, points in plan:
        for point in points:
            row = measure(runner, sample, point, not args.no_flip, converged=not args.goal)
            rows.append(row)
            if row["status"] == "ok":
                print(f"{sample.name:13} {point.name:17} {row['frame_ms']:9.3f} ms  "
                      f"PSNR {row['psnr_db']:7.2f} dB  FLIP {row['mean_flip']:.5f}", flush=True)
        # The simulator itself: the functional run against the cycle-level one, the best
        # of SIM_REPEATS runs each (the shared machine's load varies).
        default = next(r for r in rows if r["sample"] == sample.name and r["point"] == "default")
        if default["status"] == "ok" and not args.goal:
            program = runner.program(sample, Point("default").compile_flags())
            functional = min(runner.simulate(sample, Point("default"), program, timing=False)[0]
                             ["host_seconds"] for _ in range(SIM_REPEATS))  # flat JSON
            timing = min([default["host_seconds"]] + [
                runner.simulate(sample, Point("default"), program)[0]["host"]["seconds"]
                for _ in range(SIM_REPEATS - 1)])
            sim_rows.append({"sample": sample.name, "instructions": default["instructions"],
                             "cycles": default["cycles"], "functional_host_seconds": functional,
                             "timing_host_seconds": timing,
                             "timing_over_functional": timing / functional
                             if functional > 0 else math.inf})
    finish(rows, out / "accuracy.csv")
    write_csv(out / "simulator.csv", SIM_COLUMNS, sim_rows)
    elapsed = time.monotonic() - start
    failed = [r for r in rows if r["status"] != "ok"]
    print(f"sweep: {len(rows)} points ({len(failed)} failed) in {elapsed:.0f} s; "
          f"wrote {out / 'accuracy.csv'}, {out / 'simulator.csv'}, {out / 'accuracy.png'}")
    front = [f"{r['sample']}:{r['point']}" for r in rows if r["pareto"] == "yes"]
    print("Pareto front: " + ", ".join(front))
    if args.goal:
        missed = [f"{r['sample']} {r['psnr_db']:.2f} dB" for r in rows
                  if r["status"] == "ok" and r["psnr_db"] < GOAL_PSNR_DB]
        if missed:
            print(f"sweep: below the {GOAL_PSNR_DB} dB goal: " + ", ".join(missed))
            return 1
        print(f"sweep: every sample meets the {GOAL_PSNR_DB} dB goal")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
