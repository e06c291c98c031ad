#!/usr/bin/python3
"""usage: plot_batch.py RESULTS.csv [--out PNG]
Plots a batch's completion time [s of sim time] and total rotor energy [kJ] against the number of robots, one line
per mode and simulator (mean over the ok runs, with the 95% Student-t interval), from the results table of
scripts/batch (config/experiments/robot_sweep.yaml is made for it). Energy is plotted for Bullet runs only.
  --out PNG   the picture (default: RESULTS.csv's folder/robot_sweep.png)
  -h, --help  this text"""
import argparse
import csv
import math
import os
import sys

from scipy import stats


def mean_ci(values):
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, 0.0
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    return mean, stats.t.ppf(0.975, n - 1) * sd / math.sqrt(n)


def series(rows, column, scale=1.0):
    """{(mode label, sim): [(robots, mean, ci)]} of `column` over the ok runs that have it."""
    groups = {}
    for row in rows:
        if row["status"] != "ok" or row.get(column) in ("", None):
            continue
        label = row["algorithm"] if row["mode"] == "online" else "offline:%s" % (row["planner"] or "default")
        groups.setdefault((label, row["sim"]), {}).setdefault(int(row["robots"]), []).append(float(row[column]) * scale)
    return {key: [(n,) + mean_ci(v) for n, v in sorted(by_n.items())] for key, by_n in sorted(groups.items())}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("results", metavar="RESULTS.csv", nargs="?")
    parser.add_argument("--out", metavar="PNG")
    args, unknown = parser.parse_known_args()
    if unknown:
        parser.error("unknown argument %s" % " ".join("'%s'" % u for u in unknown))
    if args.results is None:
        parser.error("no RESULTS.csv given")
    if not os.path.isfile(args.results):
        parser.error("%s does not exist" % args.results)
    with open(args.results, encoding="utf-8") as stream:
        rows = list(csv.DictReader(stream))
    for column in ("robots", "status", "mode", "sim", "completion_time_s"):
        if rows and column not in rows[0]:
            parser.error("%s has no column %s (not a scripts/batch results table?)" % (args.results, column))
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.results)), "robot_sweep.png")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (time_ax, energy_ax) = plt.subplots(1, 2, figsize=(10, 4))
    for (label, sim), points in series(rows, "completion_time_s").items():
        time_ax.errorbar([p[0] for p in points], [p[1] for p in points], yerr=[p[2] for p in points], marker="o",
                         capsize=3, label="%s, %s" % (label, sim))
    for (label, sim), points in series([r for r in rows if r["sim"] == "bullet"], "energy_j_total", 1e-3).items():
        energy_ax.errorbar([p[0] for p in points], [p[1] for p in points], yerr=[p[2] for p in points], marker="o",
                           capsize=3, label="%s, %s" % (label, sim))
    time_ax.set_xlabel("robots")
    time_ax.set_ylabel("time to complete coverage [s sim]")
    energy_ax.set_xlabel("robots")
    energy_ax.set_ylabel("rotor energy of all robots [kJ]")
    for ax in (time_ax, energy_ax):
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out + ".tmp.png", dpi=90)
    os.replace(out + ".tmp.png", out)
    print("plot_batch: %s" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
