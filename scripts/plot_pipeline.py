#!/usr/bin/python3
"""usage: plot_pipeline.py [--data DIR] [--out DOCS_DIR]
Turns the agreement study's runs (DIR/runs.csv, written by scripts/study-pipeline) into DIR/summary.csv,
DOCS_DIR/img/pipeline/*.png and DOCS_DIR/results-pipeline.md: max, total and std of the path lengths and the
completion time, mean +- 95% interval per problem, algorithm and simulator, each simulator compared with the full
stack in Bullet, and how much faster the discrete simulator is.
  --data DIR      folder of runs.csv (default docs/data/pipeline)
  --out DOCS_DIR  docs folder (default docs)
  -h, --help      this text"""
import argparse
import csv
import math
import os
import sys

from scipy import stats

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIMULATORS = ("discrete-sync", "discrete-async", "ros-kinematic", "ros-bullet")
REFERENCE = "ros-bullet"  # the full stack in the multirotor simulator: what the others stand in for
ALGORITHMS = (("nc", "Node Counting"), ("lrta", "LRTA*"), ("ec", "Edge Counting"), ("pg", "PatrolGRAPH*"))
METRICS = (("max_length", "max l_i"), ("total_length", "sum l_i"), ("std_length", "sigma(l_i)"))


def mean_ci(values):
    """Mean and half-width of the two-sided 95% Student-t interval of the mean (0 for one value)."""
    n = len(values)
    if n == 0:
        return None, None
    mean = sum(values) / n
    if n == 1:
        return mean, 0.0
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    return mean, stats.t.ppf(0.975, n - 1) * sd / math.sqrt(n)


def read_runs(path):
    with open(path, encoding="utf-8") as stream:
        return list(csv.DictReader(stream))


def summarize(runs):
    """{(problem, algorithm, simulator): figures} over the complete runs; counts the others."""
    groups = {}
    for run in runs:
        groups.setdefault((run["problem"], run["algorithm"], run["simulator"]), []).append(run)
    summary = {}
    for key, members in groups.items():
        done = [r for r in members if r["status"] == "ok" and r["complete"] in ("True", "true", "1")]
        figures = {"runs": len(members), "complete": len(done), "set": members[0]["set"],
                   "robots": int(members[0]["robots"])}
        for column, _ in METRICS + (("completion_time_s", ""), ("wall_time_s", "")):
            values = [float(r[column]) for r in done if r[column] not in ("", None)]
            figures[column] = mean_ci(values)
        summary[key] = figures
    return summary


def fmt(pair, digits=1):
    mean, ci = pair
    if mean is None:
        return "-"
    return "%.*f ± %.*f" % (digits, mean, digits, ci)


def differs(a, b):
    """Whether two (mean, ci) figures differ by more than their combined 95% interval."""
    if a[0] is None or b[0] is None:
        return None
    return abs(a[0] - b[0]) > math.sqrt(a[1] ** 2 + b[1] ** 2)


def problems_in(summary):
    order = []
    for problem, _, _ in sorted(summary, key=lambda k: (k[0].startswith("city"), k[0])):
        if problem not in order:
            order.append(problem)
    return order


def write_summary_csv(summary, path):
    with open(path + ".tmp", "w", encoding="utf-8", newline="") as stream:
        writer = csv.writer(stream)
        writer.writerow(["problem", "set", "robots", "algorithm", "simulator", "runs", "complete"] +
                        ["%s_%s" % (c, part) for c, _ in METRICS + (("completion_time_s", ""), ("wall_time_s", ""))
                         for part in ("mean", "ci95")])
        for (problem, algorithm, simulator), f in sorted(summary.items()):
            row = [problem, f["set"], f["robots"], algorithm, simulator, f["runs"], f["complete"]]
            for c, _ in METRICS + (("completion_time_s", ""), ("wall_time_s", "")):
                mean, ci = f[c]
                row += ["" if mean is None else "%.4f" % mean, "" if ci is None else "%.4f" % ci]
            writer.writerow(row)
    os.replace(path + ".tmp", path)


def agreement_counts(summary):
    """{(simulator, metric): (differing, compared)} against REFERENCE over every problem and algorithm."""
    counts = {}
    for (problem, algorithm, simulator), f in summary.items():
        if simulator == REFERENCE:
            continue
        reference = summary.get((problem, algorithm, REFERENCE))
        if reference is None:
            continue
        for column, _ in METRICS:
            d = differs(f[column], reference[column])
            if d is None:
                continue
            diff, total = counts.get((simulator, column), (0, 0))
            counts[(simulator, column)] = (diff + int(d), total + 1)
    return counts


def speed_ratios(summary):
    """Geometric mean over problems and algorithms of (ROS wall time per run) / (discrete wall time per run)."""
    ratios = {}
    for (problem, algorithm, simulator), f in summary.items():
        if not simulator.startswith("ros"):
            continue
        discrete = summary.get((problem, algorithm, "discrete-sync"))
        if discrete is None or discrete["wall_time_s"][0] in (None, 0) or f["wall_time_s"][0] is None:
            continue
        ratios.setdefault(simulator, []).append(f["wall_time_s"][0] / discrete["wall_time_s"][0])
    return {s: math.exp(sum(math.log(r) for r in v) / len(v)) for s, v in ratios.items()}


def plot(summary, img_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(img_dir, exist_ok=True)
    problems = problems_in(summary)
    fig, axes = plt.subplots(1, len(ALGORITHMS), figsize=(4 * len(ALGORITHMS), 4.2), sharey=False)
    width = 0.2
    for ax, (algorithm, name) in zip(axes, ALGORITHMS):
        for s, simulator in enumerate(SIMULATORS):
            means, cis = [], []
            for problem in problems:
                f = summary.get((problem, algorithm, simulator))
                mean, ci = f["max_length"] if f else (None, None)
                means.append(mean or 0)
                cis.append(ci or 0)
            ax.bar([p + (s - 1.5) * width for p in range(len(problems))], means, width, yerr=cis, capsize=2,
                   label=simulator)
        ax.set_title(name)
        ax.set_xticks(range(len(problems)))
        ax.set_xticklabels([p.replace("_", "\n", 1) for p in problems], fontsize=7)
        ax.set_ylabel("max l_i [moves]")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(img_dir, "max_length.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def verdict(simulator, reference, flags):
    """The last column of a problem's table: how a simulator's row compares with the Bullet row."""
    if simulator == REFERENCE:
        return "reference"
    if reference is None:
        return "no Bullet runs"
    return ", ".join(flags) + " differ" if flags else "agrees"


def write_markdown(summary, runs, image, md_path, explanations):
    problems = problems_in(summary)
    counts = agreement_counts(summary)
    ratios = speed_ratios(summary)
    incomplete = [(k, f) for k, f in sorted(summary.items()) if f["complete"] < f["runs"]]
    lines = ["# The discrete simulator against the full ROS stack", "",
             "<!-- generated by scripts/plot_pipeline.py from docs/data/pipeline/runs.csv; do not edit by hand -->",
             "", "Regenerate (the runs, then this page):", "", "    scripts/study-pipeline --samples 10", "",
             "After a change to one algorithm, `--algorithms pg` (a comma list) reruns only its rows and keeps the "
             "others' rows of runs.csv.", "",
             "Problems: the thesis's Set 1 (omega 1, 3 robots, 4x4 / 6x6 / 8x8) and Set 3 (omega 1, 6x6, 2 / 4 / 6 "
             "robots) of ch. 5, min c = 1, on the same generated maps for every simulator (`coverage generate-map "
             "--omega 1 --seed k`, k = 1..10), and the bundled city map (maps/city_20x20.txt) with 6 robots and 10 "
             "tie-breaking seeds. Every robot starts at the first free cell. Simulators:", "",
             "- `discrete-sync`: `coverage online`, synchronous steps (every robot moves one edge per step, in id "
             "order, seeing every earlier move);",
             "- `discrete-async`: `coverage online --async --jitter 0.3` (a move takes 1 ± 0.3 time units, messages "
             "delivered at once);",
             "- `ros-kinematic`: online.launch `sim:=kinematic` through scripts/batch (quad nodes, updateLRTACount, "
             "straight-line vehicles at 2 m/s, sim_clock at 20x);",
             "- `ros-bullet`: online.launch `sim:=bullet` (the Bullet multirotor model with the ch. 6 controllers), "
             "the reference.", "",
             "Cells: mean ± half-width of the 95%% Student-t interval over the complete runs (%d runs in all). A "
             "difference counts when it exceeds the combined interval sqrt(ci_a^2 + ci_b^2)." % len(runs), ""]
    if incomplete:
        lines.append("Runs that did not complete (left out of the means): " + "; ".join(
            "%s %s %s: %d of %d complete" % (k[0], k[1], k[2], f["complete"], f["runs"]) for k, f in incomplete))
        lines.append("")
    lines += ["## Agreement with the full stack in Bullet", "",
              "| simulator | " + " | ".join("%s differs" % label for _, label in METRICS) + " |",
              "|---|" + "---|" * len(METRICS)]
    for simulator in SIMULATORS:
        if simulator == REFERENCE:
            continue
        cells = []
        for column, _ in METRICS:
            diff, total = counts.get((simulator, column), (0, 0))
            cells.append("%d of %d" % (diff, total))
        lines.append("| %s | %s |" % (simulator, " | ".join(cells)))
    lines += ["", "Wall time per run, geometric mean over problems and algorithms, against `discrete-sync` (one "
              "`coverage online` process, map loading included): " + ", ".join(
                  "%s x%.0f" % (s, ratios[s]) for s in ("ros-kinematic", "ros-bullet") if s in ratios) +
              " (2 launch runs in parallel on this 2-core machine)." if ratios else "", ""]
    lines += ["## What the differences come from", ""] + explanations + [""]
    lines += ["![max l_i per simulator](%s)" % os.path.relpath(image, os.path.dirname(md_path)), ""]
    for problem in problems:
        first = next(f for k, f in summary.items() if k[0] == problem)
        lines += ["## %s (%s, %d robots)" % (problem, first["set"], first["robots"]), "",
                  "| algorithm | simulator | max l_i | sum l_i | sigma(l_i) | completion [s sim] | wall per run [s] |"
                  " vs Bullet |", "|---|---|---|---|---|---|---|---|"]
        for algorithm, name in ALGORITHMS:
            reference = summary.get((problem, algorithm, REFERENCE))
            for simulator in SIMULATORS:
                f = summary.get((problem, algorithm, simulator))
                if f is None:
                    continue
                flags = []
                if reference is not None and simulator != REFERENCE:
                    flags = [label for column, label in METRICS if differs(f[column], reference[column])]
                lines.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
                    name, simulator, fmt(f["max_length"]), fmt(f["total_length"]), fmt(f["std_length"], 2),
                    fmt(f["completion_time_s"]) if simulator.startswith("ros") else "-",
                    fmt(f["wall_time_s"], 3 if simulator.startswith("discrete") else 1),
                    verdict(simulator, reference, flags)))
        lines.append("")
    with open(md_path + ".tmp", "w", encoding="utf-8") as stream:
        stream.write("\n".join(lines))
    os.replace(md_path + ".tmp", md_path)


def read_explanations(path):
    """The page's explanations of the differences (docs/data/pipeline/explanations.md, written by hand after
    reading the numbers; a missing file gives a line that says so)."""
    if not os.path.exists(path):
        return ["(no explanations written yet: docs/data/pipeline/explanations.md)"]
    with open(path, encoding="utf-8") as stream:
        return stream.read().rstrip("\n").splitlines()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--data", default=os.path.join(ROOT, "docs", "data", "pipeline"))
    parser.add_argument("--out", default=os.path.join(ROOT, "docs"))
    args = parser.parse_args()
    runs_path = os.path.join(args.data, "runs.csv")
    if not os.path.isfile(runs_path):
        parser.error("%s does not exist (run scripts/study-pipeline)" % runs_path)
    runs = read_runs(runs_path)
    summary = summarize(runs)
    write_summary_csv(summary, os.path.join(args.data, "summary.csv"))
    image = plot(summary, os.path.join(args.out, "img", "pipeline"))
    md_path = os.path.join(args.out, "results-pipeline.md")
    write_markdown(summary, runs, image, md_path, read_explanations(os.path.join(args.data, "explanations.md")))
    print("plot_pipeline: %s, %s" % (md_path, image))
    return 0


if __name__ == "__main__":
    sys.exit(main())
