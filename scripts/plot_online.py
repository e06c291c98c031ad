#!/usr/bin/python3
"""Plots and report of the online chapter-5 experiments (`coverage experiments-online`).

Reads DATA/online_experiments.csv, robot_sweep_loss.csv, count_maps.csv and online_experiments.json (written by
`coverage experiments-online --out-dir DATA`) and scripts/thesis_tables_online.csv (the thesis's Tables 5.1-5.5),
writes PNGs into IMG and the markdown report MD (docs/results-online.md), which puts our numbers beside the
thesis's. Optional: an asynchronous run (--data-async) for sigma, and a run of the set 'maps' (--data-maps, issue
16) for PatrolGRAPH* against the others on fixed city and Moving AI maps.
Usage: plot_online.py [--data DIR] [--img DIR] [--md FILE] [--data-async DIR] [--data-maps DIR ...] [--thesis CSV]
                      [--command TEXT]
"""
import argparse
import csv
import glob
import io
import json
import math
import os
import sys

# matplotlib and numpy are imported by import_plotting() once the arguments are read (--help stays quick).
plt = None
np = None


def import_plotting():
    global plt, np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot
    import numpy

    plt, np = matplotlib.pyplot, numpy

ALGORITHMS = ["nc", "lrta", "ec", "pg"]
NAMES = {"nc": "Node Counting", "lrta": "LRTA*", "ec": "Edge Counting", "pg": "PatrolGRAPH*"}
COLOURS = {"nc": "tab:blue", "lrta": "tab:orange", "ec": "tab:green", "pg": "tab:red"}
TABLE_OF = {"nc": "5.2", "lrta": "5.3", "ec": "5.4", "pg": "5.5"}
# Two-sided 95% Student t quantile for the thesis's 5 samples (4 degrees of freedom).
T975_DOF4 = 2.7764451


def read_csv(path):
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(io.StringIO("".join(lines))))


def key(row):
    return (row["algorithm"], row["set"], int(row["size"]), int(row["omega"]), int(row["robots"]), int(row["min_c"]))


def num(text):
    return float(text) if text not in ("", None) else None


def fmt(mean, ci, digits):
    return f"{mean:.{digits}f} ± {ci:.{digits}f}"


def plot_sweep(rows, loss_rows, img_dir):
    """Figs. 5.6-5.8 analogues: indexes vs number of robots, one line per algorithm, 95% CI bars."""
    written = []
    sizes = sorted({int(r["size"]) for r in rows if r["set"] == "sweep"})
    for size in sizes:
        fig, axes = plt.subplots(1, 4, figsize=(17, 4.2))
        panels = [("max", r"$\max(\ell_i)$ [moves]"), ("total", r"$\sum\ell_i$ [moves]"),
                  ("std", r"$\sigma(\ell_i)$ [moves]")]
        for algorithm in ALGORITHMS:
            sel = sorted((r for r in rows if r["set"] == "sweep" and int(r["size"]) == size
                          and r["algorithm"] == algorithm), key=lambda r: int(r["robots"]))
            if not sel:
                continue
            robots = [int(r["robots"]) for r in sel]
            for ax, (col, label) in zip(axes, panels):
                ax.errorbar(robots, [float(r[col + "_mean"]) for r in sel], yerr=[float(r[col + "_ci95"]) for r in sel],
                            marker="o", ms=3, capsize=3, color=COLOURS[algorithm], label=NAMES[algorithm])
                ax.set_ylabel(label)
            loss = sorted((r for r in loss_rows if r["algorithm"] == algorithm and int(r["size"]) == size),
                          key=lambda r: int(r["robots"]))
            if loss:
                axes[3].plot([int(r["robots"]) for r in loss], [float(r["loss"]) for r in loss], marker="o", ms=3,
                             color=COLOURS[algorithm], label=NAMES[algorithm])
                best = int(loss[0]["r_best"])
                best_loss = [float(r["loss"]) for r in loss if int(r["robots"]) == best][0]
                axes[3].plot([best], [best_loss], marker="*", ms=14, color=COLOURS[algorithm], mec="black")
        axes[3].set_ylabel(r"loss $\mathcal{L}_R$ (eq. 5.2; $\star$ = $R_{best}$)")
        axes[1].set_yscale("log")
        axes[0].set_yscale("log")
        for ax in axes:
            ax.set_xlabel("number of robots R")
            ax.set_xticks(range(1, 11))
            ax.grid(True, alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.suptitle(f"Performance indexes vs number of robots, {size}x{size} free grid (mean ± 95% CI)")
        fig.tight_layout()
        name = f"sweep_{size}x{size}.png"
        fig.savefig(os.path.join(img_dir, name), dpi=90)
        plt.close(fig)
        written.append(name)
    return written


def plot_count_maps(count_rows, img_dir):
    """Figs. 3.2-3.5 analogues: mean visits per cell after T steps, PG* uniform vs optimised P, and NC/LRTA*/EC."""
    if not count_rows:
        return None
    variants = ["pg_uniform", "pg_optimised", "nc", "lrta", "ec"]
    titles = {"pg_uniform": "PG*, uniform P", "pg_optimised": "PG*, optimised P", "nc": "Node Counting",
              "lrta": "LRTA*", "ec": "Edge Counting"}
    steps = sorted({int(r["steps"]) for r in count_rows})
    width, height = int(count_rows[0]["width"]), int(count_rows[0]["height"])
    fig, axes = plt.subplots(len(steps), len(variants), figsize=(2.9 * len(variants) + 1, 3.0 * len(steps)),
                             squeeze=False, constrained_layout=True)
    for i, t in enumerate(steps):
        grids = {}
        for v in variants:
            grid = np.zeros((height, width))
            for r in count_rows:
                if r["variant"] == v and int(r["steps"]) == t:
                    grid[int(r["row"]), int(r["col"])] = float(r["mean_visits"])
            grids[v] = grid
        vmax = max(g.max() for g in grids.values())
        for j, v in enumerate(variants):
            ax = axes[i][j]
            g = grids[v]
            im = ax.imshow(g, cmap="jet", vmin=0, vmax=vmax)
            cv = g.std() / g.mean() if g.mean() > 0 else 0
            ax.set_title(f"{titles[v]}, T={t}\nmin {g.min():.1f} max {g.max():.1f} CV {cv:.2f}", fontsize=9)
            ax.set_xticks(range(width))
            ax.set_yticks(range(height))
            ax.plot([0], [2], marker="s", ms=7, mfc="none", mec="white")
        fig.colorbar(im, ax=list(axes[i]), shrink=0.85, label="mean visits")
    fig.suptitle("Count maps, 5x5 free grid, 3 robots from (row 2, col 0) (white square), mean over samples")
    name = "count_maps.png"
    fig.savefig(os.path.join(img_dir, name), dpi=90)
    plt.close(fig)
    return name


def best_robot_count(loss_rows, lam):
    """R_best of eq. 5.3 for weights lam, each index normalised by its maximum over R (as robotCountLoss)."""
    cols = ("max_mean", "total_mean", "std_mean")
    top = [max(float(r[c]) for r in loss_rows) for c in cols]
    best, best_loss = None, None
    for r in loss_rows:
        loss = sum(l_ * (float(r[c]) / t if t > 0 else 0.0) for l_, c, t in zip(lam, cols, top))
        if best_loss is None or loss < best_loss - 1e-12:
            best, best_loss = int(r["robots"]), loss
    return best


def thesis_spread(ours, col):
    """Half-width of a 95% CI of a 5-sample mean if the thesis's samples had our spread."""
    sd = float(ours[col + "_sd"])
    return T975_DOF4 * sd / math.sqrt(5)


def compare(thesis_value, ours, col):
    """'' when the thesis value is within the combined 95% intervals (ours with n samples, the thesis's 5 with our
    spread), else 'ours lower'/'ours higher' with the ratio."""
    if thesis_value is None:
        return None
    mean, ci = float(ours[col + "_mean"]), float(ours[col + "_ci95"])
    tolerance = math.hypot(ci, thesis_spread(ours, col))
    if abs(thesis_value - mean) <= tolerance:
        return ""
    ratio = mean / thesis_value if thesis_value else float("inf")
    return f"ours {'lower' if mean < thesis_value else 'higher'} (x{ratio:.2f})"


GENERIC_REASON = ("different random maps (the thesis's are unpublished, ours 25% blocked) and noisy 5-sample thesis "
                  "means")
SIGMA_REASON = "sigma: synchronous steps keep our lengths within one move (see Setup and the sigma section)"


def explain(thesis_row, flags):
    """One line on why a row differs: the hand-written reason of the thesis data file, else the generic one."""
    reasons = []
    if thesis_row["min_c"] != thesis_row["min_c_extracted"] and thesis_row["min_c_extracted"]:
        reasons.append(f"thesis label min c = {thesis_row['min_c_extracted']} read as {thesis_row['min_c']} "
                       "(Table 5.5 lists Set 4 upside down)")
    if flags.get("max") or flags.get("total"):
        reasons.append(thesis_row.get("why_differs") or GENERIC_REASON)
    if flags.get("std"):
        reasons.append(SIGMA_REASON)
    return "; ".join(reasons)


def mean_of(ours, k, col="max"):
    row = ours.get(k)
    return None if row is None else float(row[col + "_mean"])


def ci_of(ours, k, col="max"):
    return float(ours[k][col + "_ci95"])


def set_keys(ours, algorithm, sets=("1", "2", "3", "4")):
    return [k for k in ours if k[0] == algorithm and k[1] in sets]


def fraction(pairs):
    """'a of b' for the pairs (x, y) with x < y."""
    return sum(1 for x, y in pairs if x < y), len(pairs)


def thesis_as_rows(thesis_rows):
    """The thesis values keyed like our rows, with max_mean/total_mean fields (rows with a value only)."""
    out = {}
    for t in thesis_rows:
        if num(t["max"]) is None:
            continue
        k = (t["algorithm"], t["set"], int(t["size"]), int(t["omega"]), int(t["robots"]), int(t["min_c"]))
        out[k] = {"max_mean": t["max"], "total_mean": t["total"]}
    return out


SHORT = {"nc": "NC", "lrta": "LRTA*", "ec": "EC", "pg": "PG*"}


def thesis_number(thesis_rows, k, col="max"):
    """The thesis's value of configuration k = (algorithm, set, size, omega, robots, min c) in column col of
    scripts/thesis_tables_online.csv (None when the extracted text lost it)."""
    for t in thesis_rows:
        if t["table"] != "5.2-robots" and key(t) == k:
            return num(t[col])
    return None


def thesis_text(thesis_rows, keys, col="max", digits=None):
    """The thesis's values of `keys` joined by '/', as printed ('%g', or `digits` decimals)."""
    values = [thesis_number(thesis_rows, k, col) for k in keys]
    return "/".join("?" if v is None else (f"{v:.{digits}f}" if digits is not None else f"{v:g}") for v in values)


def thesis_r_best(thesis_rows):
    """§5.2: the thesis's R_best of Node Counting per free n x n grid, {n: R_best} (rows of table 5.2-robots)."""
    return {int(t["size"]): int(t["robots"]) for t in thesis_rows if t["table"] == "5.2-robots"}


def verdict(hit, total):
    if total == 0:
        return "not run"
    if hit == total:
        return "holds"
    return "holds mostly" if hit >= 0.75 * total else ("partly" if hit > 0 else "does not hold")


def paired(src, a, b, sets=("1", "2", "3", "4"), col="max"):
    """(a's mean, b's mean) of every configuration of `sets` that both algorithms ran."""
    pairs = []
    for k in set_keys(src, a, sets):
        kb = (b,) + k[1:]
        if kb in src:
            pairs.append((mean_of(src, k, col), mean_of(src, kb, col)))
    return pairs


def single(algorithm, min_c):
    """The Table 5.1 configuration: one robot on the 4x4 free grid."""
    return (algorithm, "single", 4, 0, 1, min_c)


def claim_single_lrta_beats_nc(ours, loss_rows, thesis, thesis_rows):
    if not all(single(a, 1) in ours for a in ("nc", "lrta")):
        return None
    pairs = [(mean_of(ours, single("lrta", c)), mean_of(ours, single("nc", c)) + 1e-9) for c in (1, 2, 5, 10)]
    hit, n = fraction(pairs)
    values = ", ".join(f"c={c}: {mean_of(ours, single('lrta', c)):.0f} vs {mean_of(ours, single('nc', c)):.0f}"
                       for c in (10, 5, 2, 1))
    on_values = all(mean_of(ours, ("lrta", "single_lrta_values", 4, 0, 1, c)) is not None and
                    mean_of(ours, ("lrta", "single_lrta_values", 4, 0, 1, c)) <=
                    mean_of(ours, single("nc", c)) + ci_of(ours, single("nc", c)) for c in (1, 2, 5, 10))
    note = "" if hit == n else ("; with LRTA* stopped on its values (set single_lrta_values) it holds" if on_values
                                else "")
    said = (f"LRTA* {thesis_text(thesis_rows, [single('lrta', c) for c in (10, 5, 2, 1)])} vs "
            f"NC {thesis_text(thesis_rows, [single('nc', c) for c in (10, 5, 2, 1)])} (c = 10/5/2/1)")
    return ("5.1.1 single robot: LRTA* always equal or better than NC", said, f"LRTA* vs NC {values}",
            verdict(hit, n) + note)


def claim_single_pg_beats_ec(ours, loss_rows, thesis, thesis_rows):
    if not all(single(a, 1) in ours for a in ("ec", "pg")):
        return None
    hit, n = fraction([(mean_of(ours, single("pg", c)), mean_of(ours, single("ec", c))) for c in (2, 5, 10)])
    once = mean_of(ours, single("ec", 1)) < mean_of(ours, single("pg", 1))
    return ("5.1.1 single robot: PG* fewer steps than EC for min c > 1, EC better for min c = 1",
            "(values lost in the extraction)",
            ", ".join(f"c={c}: PG* {mean_of(ours, single('pg', c)):.0f} vs EC {mean_of(ours, single('ec', c)):.0f}"
                      for c in (10, 5, 2, 1)),
            verdict(hit + once, n + 1))


def vertex_vs_edge(src):
    """(max(NC, LRTA*), min(EC, PG*), key) of every configuration of Sets 1-4 and Table 5.1 all four ran."""
    rows = []
    for k in set_keys(src, "nc", ("1", "2", "3", "4", "single")):
        others = [(a,) + k[1:] for a in ("lrta", "ec", "pg")]
        if all(o in src for o in others):
            rows.append((max(mean_of(src, k), mean_of(src, others[0])),
                         min(mean_of(src, others[1]), mean_of(src, others[2])), k))
    return rows


def claim_vertex_counting_shorter(ours, loss_rows, thesis, thesis_rows):
    vertex = vertex_vs_edge(ours)
    if not vertex:
        return None
    hit, n = fraction([(x, y) for x, y, _ in vertex])
    misses = ", ".join(f"set {k[1]} {k[2]}x{k[2]} omega {k[3]} {k[4]} robots min c {k[5]}"
                       for x, y, k in vertex if not x < y)
    th, tn = fraction([(x, y) for x, y, _ in vertex_vs_edge(thesis)])
    return ("5.1.1/5.3 NC and LRTA* paths always shorter than EC and PG*", f"{th} of {tn} rows",
            f"max(NC, LRTA*) < min(EC, PG*) in {hit} of {n} rows (Sets 1-4 and Table 5.1)"
            + (f"; not in: {misses}" if misses else ""), verdict(hit, n))


def claim_nc_beats_lrta(ours, loss_rows, thesis, thesis_rows):
    pairs = paired(ours, "nc", "lrta")
    if not pairs:
        return None
    hit, n = fraction(pairs)
    hit_t, n_t = fraction(paired(ours, "nc", "lrta", col="total"))
    th, tn = fraction(paired(thesis, "nc", "lrta"))
    return ("5.1.3 multi-robot: NC better than LRTA* in almost all cases", f"NC shorter max in {th} of {tn} rows",
            f"NC shorter max in {hit} of {n} rows, shorter total in {hit_t} of {n_t}", verdict(hit, n))


def claim_set4_nc_energy(ours, loss_rows, thesis, thesis_rows):
    nc, lrta = ("nc", "4", 6, 1, 3, 10), ("lrta", "4", 6, 1, 3, 10)
    if nc not in ours or lrta not in ours:
        return None
    return ("5.1.3 Set 4, min c = 10: total energy NC far below LRTA*",
            f"NC {thesis_text(thesis_rows, [nc], 'total')} vs LRTA* {thesis_text(thesis_rows, [lrta], 'total')}",
            f"NC {mean_of(ours, nc, 'total'):.0f} ± {ci_of(ours, nc, 'total'):.0f} vs LRTA* "
            f"{mean_of(ours, lrta, 'total'):.0f} ± {ci_of(ours, lrta, 'total'):.0f}",
            verdict(*fraction([(mean_of(ours, nc, "total"), mean_of(ours, lrta, "total"))])))


def claim_ec_beats_pg_single_coverage(ours, loss_rows, thesis, thesis_rows):
    pairs = paired(ours, "ec", "pg", sets=("1", "2", "3"))
    if not pairs:
        return None
    hit, n = fraction(pairs)
    th, tn = fraction(paired(thesis, "ec", "pg", sets=("1", "2", "3")))
    return ("5.1.4 single coverage (Sets 1-3): EC on average faster than PG*", f"EC shorter max in {th} of {tn} rows",
            f"EC shorter max in {hit} of {n} rows", verdict(hit, n))


def claim_pg_longer_with_omega(ours, loss_rows, thesis, thesis_rows):
    if not all(("pg", "2", 6, w_, 3, 1) in ours for w_ in (1, 2, 3)):
        return None
    set2 = lambda a: [(a, "2", 6, w_, 3, 1) for w_ in (1, 2, 3)]  # noqa: E731
    trend = {a: [mean_of(ours, k) for k in set2(a)] for a in ALGORITHMS if (a, "2", 6, 1, 3, 1) in ours}
    text = "; ".join(f"{NAMES[a]} {' / '.join(f'{v:.0f}' for v in vals)}" for a, vals in trend.items())
    pg = trend["pg"]
    if pg[0] < pg[1] < pg[2]:
        pg_verdict = "holds for PG*"
    elif pg[2] > max(pg[0], pg[1]):
        pg_verdict = "partly: PG* longest at omega 3 (dead ends, delta(G) = 1), not increasing from omega 1 to 2"
    else:
        pg_verdict = "does not hold"
    said = (f"PG* {thesis_text(thesis_rows, set2('pg'))}; "
            + ", ".join(f"{SHORT[a]} {thesis_text(thesis_rows, set2(a))}" for a in ("nc", "lrta", "ec"))
            + " (omega 1/2/3)")
    return ("5.1.5 Set 2: PG* longer paths for growing omega (smaller delta(G)), unlike the others", said,
            f"max for omega 1/2/3: {text}", pg_verdict)


def claim_set4_pg_beats_ec(ours, loss_rows, thesis, thesis_rows):
    k, kec = ("pg", "4", 6, 1, 3, 10), ("ec", "4", 6, 1, 3, 10)
    if k not in ours or kec not in ours:
        return None
    pg, ec = mean_of(ours, k), mean_of(ours, kec)
    within = abs(pg - ec) <= ci_of(ours, k) + ci_of(ours, kec)
    return ("5.1.5 Set 4, min c = 10: PG* better than EC in the long run",
            f"PG* {thesis_text(thesis_rows, [k])} vs EC {thesis_text(thesis_rows, [kec])}",
            f"PG* {pg:.1f} ± {ci_of(ours, k):.1f} vs EC {ec:.1f} ± {ci_of(ours, kec):.1f}",
            ("holds" if pg < ec else "does not hold") + (" (difference within the 95% intervals)" if within else ""))


def claim_r_best_grows(ours, loss_rows, thesis, thesis_rows):
    best = {int(r["size"]): int(r["r_best"]) for r in loss_rows if r["algorithm"] == "nc"}
    if not best:
        return None
    theirs = thesis_r_best(thesis_rows)
    said = (" / ".join(str(theirs[s]) for s in sorted(theirs)) + " ("
            + " / ".join(f"{s}x{s}" for s in sorted(theirs)) + ")")
    return ("5.2 NC: R_best grows with the map", said, " / ".join(str(best[s]) for s in sorted(best)),
            "holds" if all(best[a] <= best[b] for a, b in zip(sorted(best), sorted(best)[1:])) else "does not hold")


CLAIMS = [claim_single_lrta_beats_nc, claim_single_pg_beats_ec, claim_vertex_counting_shorter, claim_nc_beats_lrta,
          claim_set4_nc_energy, claim_ec_beats_pg_single_coverage, claim_pg_longer_with_omega, claim_set4_pg_beats_ec,
          claim_r_best_grows]


def claims(ours, loss_rows, thesis, thesis_rows):
    """The thesis's qualitative conclusions of chapter 5 checked on our rows: (claim, thesis says, ours, verdict),
    one function per conclusion (CLAIMS); the thesis's numbers come from scripts/thesis_tables_online.csv."""
    found = (check(ours, loss_rows, thesis, thesis_rows) for check in CLAIMS)
    return [c for c in found if c is not None]


def cell(thesis_value, ours, col, digits):
    t = "—" if thesis_value is None else (f"{thesis_value:g}")
    o = fmt(float(ours[col + "_mean"]), float(ours[col + "_ci95"]), digits)
    return t, o


def write_sigma_section(w, ours, async_rows, async_meta, thesis_rows):
    """sigma(l_i): thesis vs our synchronous and asynchronous runs (Sets 1-4)."""
    asy = {key(r): r for r in async_rows}
    sigma_c10 = ", ".join(thesis_text(thesis_rows, [(a, "4", 6, 1, 3, 10)], "std", 2) for a in ("ec", "pg"))
    jitter = async_meta.get("move_time_jitter", 0)
    w("## sigma(l_i) in asynchronous time\n")
    w(f"Sets 1-4 again with `--async-jitter {jitter:g}`: event-driven time, every move lasts U[1 - {jitter:g}, "
      f"1 + {jitter:g}] time units (perfect channel), so robots drift apart as V-REP quadcopters do; the run "
      f"stops at the coverage instant. Same seeds and maps, {async_meta['samples']} samples "
      f"(`docs/data/online/async/`, {async_meta['runtime_s']:.1f} s).\n")
    w("| algorithm | set | omega | robots | grid | min c | thesis sigma | ours sigma, sync | ours sigma, async | "
      "thesis max | ours max, async |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    within, within_sync = [0, 0], 0
    for t in thesis_rows:
        if t["set"] not in ("1", "2", "3", "4"):
            continue
        k = (t["algorithm"], t["set"], int(t["size"]), int(t["omega"]), int(t["robots"]), int(t["min_c"]))
        if k not in ours or k not in asy:
            continue
        o, a = ours[k], asy[k]
        ts = num(t["std"])
        if ts is not None:
            within[1] += 1
            within[0] += compare(ts, a, "std") == ""
            within_sync += compare(ts, o, "std") == ""
        w(f"| {NAMES[t['algorithm']]} | {t['set']} | {t['omega']} | {t['robots']} | {t['size']}x{t['size']} | "
          f"{t['min_c']} | {t['std']} | {fmt(float(o['std_mean']), float(o['std_ci95']), 2)} | "
          f"{fmt(float(a['std_mean']), float(a['std_ci95']), 2)} | {t['max']} | "
          f"{fmt(float(a['max_mean']), float(a['max_ci95']), 1)} |")
    w("")
    w(f"With asynchronous timing {within[0]} of {within[1]} thesis sigma values lie within the combined 95% "
      f"interval (synchronous: {within_sync} of {within[1]}). The remaining gap, largest at min c = 10 for Edge "
      "Counting and "
      f"PatrolGRAPH* (thesis {sigma_c10}), needs more drift than this jitter gives: V-REP flight times also vary "
      "with the waypoint planner and the controller, which our model does not represent.\n")


def map_rows_by_key(map_rows):
    """Set 'maps' rows keyed by (algorithm, map, robots, min c)."""
    return {(r["algorithm"], r["map"], int(r["robots"]), int(r["min_c"])): r for r in map_rows}


def map_names(map_rows):
    """The maps of set 'maps' in run order."""
    names = []
    for r in map_rows:
        if r["map"] not in names:
            names.append(r["map"])
    return names


def difference(a, b):
    """-1 when row a's mean max(l_i) is below b's by more than the combined 95% half-widths
    sqrt(ci_a^2 + ci_b^2), +1 when above by more, 0 otherwise (not resolved by these samples)."""
    ma, mb = float(a["max_mean"]), float(b["max_mean"])
    tolerance = math.hypot(float(a["max_ci95"]), float(b["max_ci95"]))
    return 0 if abs(ma - mb) <= tolerance else (-1 if ma < mb else 1)


def pg_vs_ec_counts(map_rows, min_c=None):
    """(PG* shorter, not resolved, PG* longer, total) over the (map, robots, min c) cells with both rows complete."""
    by = map_rows_by_key(map_rows)
    counts = [0, 0, 0]
    for (a, m, robots, c), pg in by.items():
        ec = by.get(("ec", m, robots, c))
        if a != "pg" or ec is None or (min_c is not None and c != min_c):
            continue
        if float(pg["completion_rate"]) < 1 or float(ec["completion_rate"]) < 1:
            continue
        counts[difference(pg, ec) + 1] += 1
    return counts[0], counts[1], counts[2], sum(counts)


def plot_maps(map_rows, img_dir):
    """Set 'maps': max(l_i) against min c per map, one colour per algorithm, solid 10 robots / dashed the larger
    count, 95% CI bars. Returns the file name, or None without rows."""
    if not map_rows:
        return None
    names = map_names(map_rows)
    robot_counts = sorted({int(r["robots"]) for r in map_rows})
    min_cs = sorted({int(r["min_c"]) for r in map_rows})
    styles = ["-", "--", ":", "-."]
    columns = min(4, len(names))
    lines_ = (len(names) + columns - 1) // columns
    fig, axes = plt.subplots(lines_, columns, figsize=(4.3 * columns, 3.6 * lines_), squeeze=False)
    by = map_rows_by_key(map_rows)
    for i, m in enumerate(names):
        ax = axes[i // columns][i % columns]
        for algorithm in ALGORITHMS:
            for j, robots in enumerate(robot_counts):
                sel = sorted((r for (a, mm, rr, _), r in by.items() if a == algorithm and mm == m and rr == robots),
                             key=lambda r: int(r["min_c"]))
                if not sel:
                    continue
                ax.errorbar([int(r["min_c"]) for r in sel], [float(r["max_mean"]) for r in sel],
                            yerr=[float(r["max_ci95"]) for r in sel], marker="o", ms=3, capsize=3,
                            linestyle=styles[j % len(styles)], color=COLOURS[algorithm],
                            label=f"{SHORT[algorithm]}, {robots} robots")
        free = float(next(r for r in map_rows if r["map"] == m)["free_cells_mean"])
        ax.set_title(f"{m} ({free:.0f} cells)", fontsize=9)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xticks(min_cs)
        ax.set_xticklabels([str(c) for c in min_cs])
        ax.minorticks_off()
        ax.set_xlabel("min c (visits per cell)")
        ax.set_ylabel(r"$\max(\ell_i)$ [moves]")
        ax.grid(True, alpha=0.3)
    for k in range(len(names), lines_ * columns):
        axes[k // columns][k % columns].axis("off")
    axes[0][0].legend(fontsize=6, ncol=2)
    fig.suptitle("Fixed maps: longest path until every cell has min c visits (mean ± 95% CI over seeds)")
    fig.tight_layout()
    name = "maps.png"
    fig.savefig(os.path.join(img_dir, name), dpi=90)
    plt.close(fig)
    return name


def write_maps_section(w, map_rows, map_meta, images):
    """Issue 16: PatrolGRAPH* (with its certified P) against EC, NC and LRTA* on fixed maps, with a verdict.
    map_meta: the JSON of each run of the set 'maps' (with its 'folder')."""
    by = map_rows_by_key(map_rows)
    names = map_names(map_rows)
    robot_counts = sorted({int(r["robots"]) for r in map_rows})
    min_cs = sorted({int(r["min_c"]) for r in map_rows})
    present = [a for a in ALGORITHMS if any(r["algorithm"] == a for r in map_rows)]
    w("## PatrolGRAPH\\* against EC, NC and LRTA\\* on fixed maps (issue 16)\n")
    runs = "; ".join(f"`{m['folder']}/`: {', '.join(os.path.basename(x) for x in m.get('maps', []))}, "
                     f"{m['samples']} samples per configuration, seed {m['seed']}, {m['runtime_s']:.0f} s wall-clock"
                     for m in map_meta)
    w(f"Set `maps` of `coverage experiments-online` ({runs}; wall-clock as measured by the runner on the shared, "
      "loaded machine): each map file is cut to the part reachable from its first free cell, where all robots "
      "start, as `coverage online --allow-unreachable` does; sample k differs from the others only in the "
      "simulation seed `sampleRunSeed(seed, k)` (tie-breaking), so the intervals measure the spread over seeds "
      "on one map. Synchronous steps, so sum(l_i) is the robot count times max(l_i) within one move per robot and only "
      "max(l_i) is shown. PatrolGRAPH\\* runs with the P of its offline phase (the certified optimum of the flow "
      f"program, epsilon {map_meta[0]['pg_epsilon']}), computed once per map.\n")
    w("| map | free cells (reachable) | samples (seeds) | PG* residual ‖λ* - λ(P)‖₂ | uniform P residual | "
      "certified |")
    w("|---|---|---|---|---|---|")
    for m in names:
        pg = next((r for r in map_rows if r["map"] == m and r["algorithm"] == "pg"), None)
        any_row = next(r for r in map_rows if r["map"] == m)
        if pg is None:
            w(f"| {m} | {float(any_row['free_cells_mean']):.0f} | {any_row['samples']} | — | — | — |")
            continue
        w(f"| {m} | {float(pg['free_cells_mean']):.0f} | {pg['samples']} | {float(pg['pg_residual']):.3g} | "
          f"{float(pg['pg_uniform_residual']):.3g} | {'yes' if float(pg['pg_certified']) == 1 else 'no'} |")
    w("")
    w("max(l_i) [moves], mean ± 95% CI. Last column: PG\\* against EC, 'shorter'/'longer' when the difference "
      "exceeds the combined interval sqrt(ci_PG\\*^2 + ci_EC^2), else 'not resolved'. A cell marked (k/n) "
      "completed only k of n samples within the step budget.\n")
    w("| map | robots | min c | " + " | ".join(NAMES[a] for a in present) + " | PG* / EC |")
    w("|---|---|---|" + "---|" * len(present) + "---|")
    for m in names:
        for robots in robot_counts:
            for c in min_cs:
                cells = []
                for a in present:
                    r = by.get((a, m, robots, c))
                    if r is None:
                        cells.append("—")
                        continue
                    text = fmt(float(r["max_mean"]), float(r["max_ci95"]), 0) if float(r["completion_rate"]) > 0 \
                        else "none complete"
                    if float(r["completion_rate"]) < 1:
                        done = round(float(r["completion_rate"]) * int(r["samples"]))
                        text += f" ({done}/{r['samples']})"
                    cells.append(text)
                pg, ec = by.get(("pg", m, robots, c)), by.get(("ec", m, robots, c))
                versus = "—"
                if pg and ec and float(pg["completion_rate"]) == 1 and float(ec["completion_rate"]) == 1:
                    ratio = float(pg["max_mean"]) / float(ec["max_mean"])
                    versus = f"x{ratio:.2f} " + {-1: "shorter", 0: "not resolved", 1: "longer"}[difference(pg, ec)]
                w(f"| {m} | {robots} | {c} | " + " | ".join(cells) + f" | {versus} |")
    w("")
    if images.get("maps"):
        w(f"![fixed maps](img/online/{images['maps']})\n")
    shorter, unresolved, longer, total = pg_vs_ec_counts(map_rows)
    top_c = max(min_cs)
    s_c, u_c, l_c, t_c = pg_vs_ec_counts(map_rows, top_c)
    w(f"**Does PG\\* beat EC once its P is really optimised?** Over the {total} (map, robots, min c) cells above, "
      f"PG\\* has the shorter max(l_i) in {shorter}, the longer in {longer}, and {unresolved} are not resolved by "
      f"the intervals; at min c = {top_c}, the 'long run' of thesis §5.1.5, {s_c} shorter, {l_c} longer, "
      f"{u_c} not resolved of {t_c}.\n")
    low_c = min(min_cs)
    if top_c > low_c:
        trend, growth = [], {a: [] for a in present}
        for m in names:
            for robots in robot_counts:
                rows_ = {(a, c): by.get((a, m, robots, c)) for a in present for c in (low_c, top_c)}
                if any(r is None or float(r["completion_rate"]) < 1 for r in rows_.values()):
                    continue
                for a in present:
                    growth[a].append(float(rows_[(a, top_c)]["max_mean"]) / float(rows_[(a, low_c)]["max_mean"]))
                if ("pg", low_c) in rows_ and ("ec", low_c) in rows_:
                    ratio = [float(rows_[("pg", c)]["max_mean"]) / float(rows_[("ec", c)]["max_mean"])
                             for c in (low_c, top_c)]
                    trend.append(f"{m} {robots} robots x{ratio[0]:.2f} to x{ratio[1]:.2f}")
        if trend:
            w(f"PG\\* / EC of max(l_i) from min c = {low_c} to {top_c}: " + "; ".join(trend) + ".\n")
        spans = [f"{NAMES[a]} x{min(g):.2f}-x{max(g):.2f}" for a, g in growth.items() if g]
        if spans:
            w(f"Growth of max(l_i) from min c = {low_c} to {top_c} over the same cells: " + ", ".join(spans) + ".")
        if growth.get("pg") and growth.get("ec") and max(growth["pg"]) < min(growth["ec"]):
            wins = [f"{m} with {robots} robots at min c = {c}" for (a, m, robots, c), pg in by.items()
                    if a == "pg" and ("ec", m, robots, c) in by and float(pg["completion_rate"]) == 1
                    and float(by[("ec", m, robots, c)]["completion_rate"]) == 1
                    and difference(pg, by[("ec", m, robots, c)]) < 0]
            w("PatrolGRAPH\\*'s longest path grows least with min c, which suggests that most of it goes to "
              "reaching the last cells it covers, when the others already have many visits. So its ratio to EC "
              "shrinks as min c grows (the thesis's 'long run'), but up to min c = "
              f"{top_c} PG\\* is resolved shorter than EC "
              + (f"only on {', '.join(wins)}." if wins else "nowhere."))
        w("")


def write_intro(w, rows, meta, command):
    """Title, how to regenerate the page and what the run was."""
    w("# Online coverage: thesis chapter 5 reproduced\n")
    w("<!-- generated by scripts/plot_online.py from docs/data/online/*.csv; do not edit by hand -->\n")
    w(f"Regenerate everything (build check, run, plots, this page) with one command:\n\n    {command}\n")
    w(f"Run: `coverage experiments-online --samples {meta['samples']} --seed {meta['seed']}` "
      f"({len(rows)} configurations, {meta['runtime_s']:.1f} s wall-clock as measured by the runner; "
      "data in `docs/data/online/`).\n")


def write_setup(w, rows, meta, thesis_rows):
    """How our runs differ from the thesis's: samples, seeds, maps, starts, time, lengths, PG*, loss, agreement."""
    w("## Setup and how it differs from the thesis\n")
    repeats = ", ".join(thesis_text(thesis_rows, [k]) + "/" + thesis_text(thesis_rows, [k], "total")
                        for k in (("nc", "1", 6, 1, 3, 1), ("nc", "2", 6, 1, 3, 1), ("nc", "4", 6, 1, 3, 1)))
    w(f"- **Samples**: {meta['samples']} per configuration (the thesis used 5). Cells show mean ± half-width of "
      "the two-sided 95% Student-t confidence interval of the mean.")
    w("- **Seeds**: sample k of every configuration uses the map `generateRandomMap(omega, size, size, "
      "sampleMapSeed(seed, size, omega, k))` and the simulation seed `sampleRunSeed(seed, k)` (SplitMix64 mixes of "
      "the parts, see `include/swarm_coverage/online/experiment.h`), so all four algorithms, robot counts and "
      "min c values see the same k-th map (a paired comparison). Configurations shared by several sets (6x6, "
      "omega 1, 3 robots, min c 1 is in Sets 1, 2 and 4) therefore give identical rows; the thesis drew new maps for "
      "each set, and its own repeats of that configuration differ "
      f"(NC: {repeats}).")
    free = {}
    for r in rows:
        if r["set"] in ("1", "2") and int(r["omega"]) > 0:
            free.setdefault((int(r["size"]), int(r["omega"])), float(r["free_cells_mean"]))
    free_text = ", ".join(f"{s_}x{s_} omega {o_}: {v:.1f}" for (s_, o_), v in sorted(free.items()))
    w("- **Maps**: omega 1-3 maps from `generateRandomMap` (target 25% blocked cells; mean free cells "
      f"{free_text}). The thesis's maps are not published and it gives no obstacle density, so absolute "
      "lengths can differ for that reason alone.")
    w("- **Starts**: the thesis does not say where the robots started in chapter 5 (each controller takes a "
      "'starting vertex' argument, Table 7.1). All robots start at the map's first free cell (lowest vertex id; "
      "the corner cell 0 on free grids, as in appendix A).")
    w("- **Time**: synchronous discrete steps (every robot moves one edge per step, in id order, decisions see "
      "all earlier moves); the run stops right after the move that completes coverage (eq. 5.1 with min c), so "
      "path lengths differ by at most one move and sigma(l_i) <= 0.5. The thesis ran V-REP in continuous time, "
      "where robots drift apart; its sigma values are therefore larger. Sets 1-4 are run a second time in "
      "asynchronous time for sigma (section 'sigma(l_i) in asynchronous time').")
    w("- **Path length**: l_i = number of moves (vertices in the path minus one); sigma is the population "
      "standard deviation over the robots. The thesis does not define either further.")
    w(f"- **PatrolGRAPH\\***: the offline phase (`optimizeTransitionMatrix`, epsilon {meta['pg_epsilon']}) runs on "
      "every sample map; with the uniform P it would make exactly Edge Counting's choices (see "
      "`PatrolGraphStar`).")
    lam = meta["lambda"]
    w(f"- **Loss (eq. 5.2)**: lambda = ({lam[0]:g}, {lam[1]:g}, {lam[2]:g}) for (max, total, sigma). The thesis "
      "gives no values, only that lambda_1 matters most, lambda_2 second and lambda_3 is 'very small' for the "
      "online algorithms: this is our choice. Each index is normalised by its maximum over R = 1..10 on that grid "
      "('after normalising' is not defined further in the thesis). R_best = argmin_R L_R (eq. 5.3), the fewest "
      "robots on a tie.")
    w("- **Agreement**: a thesis value counts as matching when it lies within the combined interval "
      "sqrt(ci_ours^2 + ci_thesis^2), where ci_thesis is the 95% half-width a 5-sample mean would have with our "
      "sample spread. Other rows get a one-line explanation.\n")


def claim_pg_beats_ec_on_maps(map_rows):
    """Thesis §5.1.5's 'PG* better than EC in the long run' on the fixed maps of set 'maps' at their largest min c
    (None without such rows)."""
    if not map_rows:
        return None
    top_c = max(int(r["min_c"]) for r in map_rows)
    shorter, unresolved, longer, total = pg_vs_ec_counts(map_rows, top_c)
    if total == 0:
        return None
    text = (f"at min c = {top_c} on {len(map_names(map_rows))} maps: PG* shorter max in {shorter}, longer in "
            f"{longer}, not resolved in {unresolved} of {total} (map, robots) cells")
    if shorter == total:
        judged = "holds"
    elif shorter == 0:
        judged = "does not hold"
    elif shorter <= total // 4:
        judged = f"does not hold ({shorter} exception{'s' if shorter > 1 else ''}, see the fixed-map section)"
    else:
        judged = verdict(shorter, total)
    return ("5.1.5 on the fixed city and Moving AI maps (issue 16), PG* with its certified P: better than EC in "
            "the long run", "(not run on such maps)", text, judged)


def write_headline(w, ours, loss_rows, thesis_rows, map_rows=()):
    """The thesis's conclusions checked on our numbers, and how many thesis values ours match."""
    w("## Headline: the thesis's conclusions on our numbers\n")
    w("Mean values over our samples (see the tables below for the 95% intervals).\n")
    w("| thesis claim (section) | thesis | ours | verdict |")
    w("|---|---|---|---|")
    checked = claims(ours, loss_rows, thesis_as_rows(thesis_rows), thesis_rows)
    on_maps = claim_pg_beats_ec_on_maps(map_rows)
    if on_maps:
        checked.append(on_maps)
    for claim, thesis_says, ours_says, verdict_text in checked:
        w(f"| {claim} | {thesis_says} | {ours_says} | {verdict_text} |")
    matched = {"max": [0, 0], "total": [0, 0]}
    for t in thesis_rows:
        k = (t["algorithm"], t["set"], int(t["size"]), int(t["omega"]), int(t["robots"]), int(t["min_c"]))
        for col in matched:
            tv = num(t[col])
            if tv is None or k not in ours:
                continue
            matched[col][1] += 1
            matched[col][0] += compare(tv, ours[k], col) == ""
    w("")
    w(f"Of the thesis's values in Tables 5.1-5.5, {matched['max'][0]} of {matched['max'][1]} max(l_i) and "
      f"{matched['total'][0]} of {matched['total'][1]} sum(l_i) lie within the combined 95% interval of ours "
      "(see Agreement above). sigma(l_i) is not comparable in synchronous steps (see Time); see the asynchronous "
      "runs in the sigma section below.\n")
    ratios = []
    for algorithm in ALGORITHMS:
        r = []
        for t in thesis_rows:
            k = (t["algorithm"], t["set"], int(t["size"]), int(t["omega"]), int(t["robots"]), int(t["min_c"]))
            if t["algorithm"] == algorithm and t["set"] in ("1", "2", "3", "4") and k in ours and num(t["max"]):
                r.append(float(ours[k]["max_mean"]) / num(t["max"]))
        if r:
            ratios.append(f"{NAMES[algorithm]} x{math.exp(sum(math.log(x) for x in r) / len(r)):.2f} "
                          f"(range x{min(r):.2f}-x{max(r):.2f})")
    if ratios:
        w("Ours / thesis max(l_i) over the Set 1-4 rows (geometric mean): " + ", ".join(ratios) + ".\n")


def write_table_5_1(w, ours, thesis_rows):
    """Table 5.1: one robot on the 4x4 free grid, with LRTA* also stopped on its c_LRTA values."""
    w("## Table 5.1: single robot, 4x4 free grid (omega 0)\n")
    w("The last column is LRTA* stopped when every LRTA value c_LRTA(v) >= min c instead of on true visits "
      "(`lrta_value_stopping`, set `single_lrta_values`): the rule the thesis's LRTA* numbers point to.\n")
    w("| algorithm | min c | thesis l(P) | ours l(P) [moves] | note | ours, stop on c_LRTA values |")
    w("|---|---|---|---|---|---|")
    for t in thesis_rows:
        if t["table"] != "5.1":
            continue
        k = (t["algorithm"], "single", 4, 0, 1, int(t["min_c"]))
        if k not in ours:
            continue
        o = ours[k]
        tv = num(t["max"])
        th, oc = cell(tv, o, "max", 1)
        if tv is None:
            note = f"not in the extracted text ({t['fragments']})"
        else:
            flag = compare(tv, o, "max")
            note = f"{flag}: {explain(t, {'max': flag})}" if flag else "matches"
        alt = ours.get(("lrta", "single_lrta_values", 4, 0, 1, int(t["min_c"])))
        alt_cell = ""
        if t["algorithm"] == "lrta" and alt is not None:
            alt_cell = fmt(float(alt["max_mean"]), float(alt["max_ci95"]), 1)
            if tv is not None:
                alt_flag = compare(tv, alt, "max")
                alt_cell += " (matches)" if not alt_flag else f" ({alt_flag})"
        w(f"| {NAMES[t['algorithm']]} | {t['min_c']} | {th} | {oc} | {note} | {alt_cell} |")
    w("")


def write_algorithm_table(w, ours, thesis_rows, algorithm):
    """Tables 5.2-5.5: one algorithm on Sets 1-4, thesis beside ours, each difference explained."""
    table = TABLE_OF[algorithm]
    w(f"## Table {table}: {NAMES[algorithm]}, Sets 1-4\n")
    w("| set | omega | robots | grid | min c | thesis max | ours max | thesis sum | ours sum | "
      "thesis sigma | ours sigma | note |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for t in thesis_rows:
        if t["table"] != table:
            continue
        k = (algorithm, t["set"], int(t["size"]), int(t["omega"]), int(t["robots"]), int(t["min_c"]))
        if k not in ours:
            continue
        o = ours[k]
        cells, flags = [], {}
        for col, digits in (("max", 1), ("total", 1), ("std", 2)):
            tv = num(t[col])
            th, oc = cell(tv, o, col, digits)
            cells += [th, oc]
            flags[col] = compare(tv, o, col)
        parts = [f"{c}: {flags[c]}" for c in ("max", "total") if flags[c]]
        if not parts and num(t["max"]):
            parts = [f"max and sum within the intervals (ours/thesis max x{float(o['max_mean']) / num(t['max']):.2f})"]
        why = explain(t, flags)
        note = "; ".join(parts + ([why] if why else []))
        w(f"| {t['set']} | {t['omega']} | {t['robots']} | {t['size']}x{t['size']} | {t['min_c']} | "
          + " | ".join(cells) + f" | {note} |")
    w("")


def write_r_best(w, loss_rows, thesis_rows, sizes):
    """§5.2: R_best per grid, the thesis's (Node Counting) and ours (all four algorithms)."""
    thesis_best = thesis_r_best(thesis_rows)
    found = [f"{thesis_best[s]} ({s}x{s})" for s in sorted(thesis_best)]
    w("R_best by eq. 5.3 with the lambda above. The thesis ran this for Node Counting only and found "
      f"{', '.join(found[:-1])} and {found[-1]}; we run all four algorithms.\n")
    w("| algorithm | " + " | ".join(f"R_best {s}x{s}" for s in sizes) + " |")
    w("|---|" + "---|" * len(sizes))
    w("| thesis, Node Counting | " + " | ".join(str(thesis_best.get(s, "—")) for s in sizes) + " |")
    for algorithm in ALGORITHMS:
        best = []
        for s in sizes:
            sel = [r for r in loss_rows if r["algorithm"] == algorithm and int(r["size"]) == s]
            best.append(sel[0]["r_best"] if sel else "—")
        if any(b != "—" for b in best):
            w(f"| ours, {NAMES[algorithm]} | " + " | ".join(best) + " |")
    w("")


def write_lambda_sensitivity(w, loss_rows, sizes):
    """R_best recomputed for other loss weights lambda; checks that the runner's own lambda gives its R_best."""
    w("Sensitivity to the unpublished weights (the same normalised means, R_best recomputed here for other "
      "lambda = (lambda_1, lambda_2, lambda_3); the first line is the runner's choice):\n")
    w("| lambda | " + " | ".join(f"{NAMES[a]} {s}x{s}" for a in ALGORITHMS for s in sizes
                                 if any(r["algorithm"] == a and int(r["size"]) == s for r in loss_rows)) + " |")
    columns = [(a, s) for a in ALGORITHMS for s in sizes
               if any(r["algorithm"] == a and int(r["size"]) == s for r in loss_rows)]
    w("|---|" + "---|" * len(columns))
    lam0 = tuple(float(loss_rows[0][f"lambda{i}"]) for i in (1, 2, 3)) if loss_rows else (1, 0.5, 0.05)
    for lam in [lam0, (1, 1, 0.05), (1, 0.25, 0.05), (1, 0.1, 0.0), (1, 0.5, 0.5)]:
        cells = []
        for a, s in columns:
            sel = sorted((r for r in loss_rows if r["algorithm"] == a and int(r["size"]) == s),
                         key=lambda r: int(r["robots"]))
            best = best_robot_count(sel, lam)
            if lam == lam0 and best != int(sel[0]["r_best"]):
                raise SystemExit(f"plot_online.py: R_best {best} differs from the runner's {sel[0]['r_best']}")
            cells.append(str(best))
        w(f"| ({lam[0]:g}, {lam[1]:g}, {lam[2]:g}) | " + " | ".join(cells) + " |")
    w("")


def write_sweep_size(w, ours, loss_rows, size, images):
    """One grid of the §5.2 sweep: max / sum / loss per robot count, and its plot."""
    w(f"### {size}x{size}\n")
    w("| R | " + " | ".join(f"{NAMES[a]} max / sum / loss" for a in ALGORITHMS
                           if any(r['algorithm'] == a for r in loss_rows)) + " |")
    present = [a for a in ALGORITHMS if any(r["algorithm"] == a for r in loss_rows)]
    w("|---|" + "---|" * len(present))
    for robots in range(1, 11):
        line = [str(robots)]
        for a in present:
            o = ours.get((a, "sweep", size, 0, robots, 1))
            lr = [r for r in loss_rows if r["algorithm"] == a and int(r["size"]) == size and int(r["robots"]) == robots]
            if o is None or not lr:
                line.append("—")
                continue
            star = " **(R_best)**" if int(lr[0]["r_best"]) == robots else ""
            line.append(f"{fmt(float(o['max_mean']), float(o['max_ci95']), 1)} / "
                        f"{fmt(float(o['total_mean']), float(o['total_ci95']), 0)} / {float(lr[0]['loss']):.3f}{star}")
        w("| " + " | ".join(line) + " |")
    w("")
    name = f"sweep_{size}x{size}.png"
    if name in images:
        w(f"![indexes vs robots, {size}x{size}](img/online/{name})\n")


def write_sweep(w, ours, loss_rows, thesis_rows, images):
    """§5.2: the number of robots on free grids (min c 1)."""
    w("## §5.2: number of robots (free grids, min c 1)\n")
    sizes = sorted({int(r["size"]) for r in loss_rows})
    write_r_best(w, loss_rows, thesis_rows, sizes)
    write_lambda_sensitivity(w, loss_rows, sizes)
    w("Where our R_best differs from the thesis: the loss is flat near its minimum (see the loss panels), so it "
      "moves with the unpublished lambda values and normalisation; with synchronous steps the sigma term is "
      "almost constant. All robots start in corner cell 0, so max(l_i) can never fall below the distance to the "
      "opposite corner, 2 (n - 1) = 8, 18, 28 moves on the n x n grid: Node Counting reaches that floor on 5x5 "
      "from 8 robots on, and more robots then only add to the total. PatrolGRAPH* with its optimised P is almost "
      "deterministic on a free grid (every sample has the same map and exact ties of Delta p, the only random "
      "choices, are rare), hence its near-zero intervals.\n")
    for size in sizes:
        write_sweep_size(w, ours, loss_rows, size, images)


def write_count_maps(w, cm, images):
    """Figs. 3.2-3.5: mean visits per cell after T steps, and the offline phase's residuals."""
    w("## Count maps (Figs. 3.2-3.5)\n")
    w(f"5x5 free grid, {cm['robots']} robots all starting at cell (row 2, col 0) = id {cm['start']} (the thesis's "
      "'(2,0)'; reading it as (x 2, y 0) gives the transposed picture), mean visits per cell over "
      f"{cm['samples']} runs after T synchronous steps (T = 100 and 200 stand in for the thesis's 10 and 20 "
      "minutes of V-REP patrolling). The data are `docs/data/online/count_maps.csv` (one line per cell id, "
      "written by `coverage experiments-online`; `--heatmap-steps` picks T). "
      f"Offline phase on this grid: residual ||lambda* - lambda(P)|| = {cm['optimised_residual']:.3g} "
      f"(uniform P: {cm['uniform_residual']:.3g}); a 5x5 grid has 13 and 12 cells in its two checkerboard classes, "
      "so a uniform lambda* is not exactly attainable (see `optimizeTransitionMatrix`). As in the thesis, the "
      "uniform P under-visits the corners (fewest in-going edges) and the optimised P evens the counts out "
      "(CV = coefficient of variation of the counts).\n")
    if images.get("count_maps"):
        w(f"![count maps](img/online/{images['count_maps']})\n")


def write_markdown(rows, loss_rows, thesis_rows, meta, images, md_path, command, async_rows=(), async_meta=None,
                   map_rows=(), map_meta=None):
    """docs/results-online.md: intro, setup, the claims, Tables 5.1-5.5, §5.2, sigma in asynchronous time, the
    count maps and the fixed maps, in that order."""
    ours = {key(r): r for r in rows}
    out = []
    w = out.append
    write_intro(w, rows, meta, command)
    write_setup(w, rows, meta, thesis_rows)
    write_headline(w, ours, loss_rows, thesis_rows, map_rows)
    write_table_5_1(w, ours, thesis_rows)
    for algorithm in ALGORITHMS:
        write_algorithm_table(w, ours, thesis_rows, algorithm)
    write_sweep(w, ours, loss_rows, thesis_rows, images)
    if async_rows and async_meta:
        write_sigma_section(w, ours, async_rows, async_meta, thesis_rows)
    if meta.get("count_maps"):
        write_count_maps(w, meta["count_maps"], images)
    if map_rows and map_meta:
        write_maps_section(w, map_rows, map_meta, images)
    with open(md_path, "w") as f:
        f.write("\n".join(out) + "\n")


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.path.join(root, "docs/data/online"))
    parser.add_argument("--img", default=os.path.join(root, "docs/img/online"))
    parser.add_argument("--md", default=os.path.join(root, "docs/results-online.md"))
    parser.add_argument("--data-async", default=os.path.join(root, "docs/data/online/async"),
                        help="a run with --async-jitter (optional): adds the sigma comparison")
    parser.add_argument("--data-maps", nargs="+", metavar="DIR",
                        help="runs of the set 'maps' (default DATA/maps and DATA/maps-city/*/; folders that do not "
                             "exist are skipped): adds PG* against the others on fixed maps")
    parser.add_argument("--thesis", default=os.path.join(root, "scripts/thesis_tables_online.csv"))
    parser.add_argument("--command", default="scripts/experiments-online")
    args = parser.parse_args()
    import_plotting()
    rows = read_csv(os.path.join(args.data, "online_experiments.csv"))
    loss_path = os.path.join(args.data, "robot_sweep_loss.csv")
    loss_rows = read_csv(loss_path) if os.path.exists(loss_path) else []
    count_path = os.path.join(args.data, "count_maps.csv")
    count_rows = read_csv(count_path) if os.path.exists(count_path) else []
    with open(os.path.join(args.data, "online_experiments.json")) as f:
        meta = json.load(f)
    thesis_rows = read_csv(args.thesis)
    os.makedirs(args.img, exist_ok=True)
    images = {name: name for name in plot_sweep(rows, loss_rows, args.img)}
    count_image = plot_count_maps(count_rows, args.img)
    if count_image:
        images["count_maps"] = count_image
    async_csv = os.path.join(args.data_async, "online_experiments.csv")
    async_rows, async_meta = [], None
    if os.path.exists(async_csv):
        async_rows = read_csv(async_csv)
        with open(os.path.join(args.data_async, "online_experiments.json")) as f:
            async_meta = json.load(f)
    map_rows, map_meta = [], []
    if args.data_maps is None:
        args.data_maps = [os.path.join(args.data, "maps")] + sorted(glob.glob(os.path.join(args.data, "maps-city/*/")))
    for folder in args.data_maps:
        maps_csv = os.path.join(folder, "online_experiments.csv")
        if os.path.exists(maps_csv):
            map_rows += [r for r in read_csv(maps_csv) if r["set"] == "maps"]
            with open(os.path.join(folder, "online_experiments.json")) as f:
                map_meta.append(json.load(f))
            map_meta[-1]["folder"] = os.path.relpath(os.path.normpath(folder), root)
    maps_image = plot_maps(map_rows, args.img)
    if maps_image:
        images["maps"] = maps_image
    write_markdown(rows, loss_rows, thesis_rows, meta, images, args.md, args.command, async_rows, async_meta,
                   map_rows, map_meta)
    print(f"wrote {args.md} and {len(images)} images in {args.img}", file=sys.stderr)


if __name__ == "__main__":
    main()
