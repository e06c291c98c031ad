#!/usr/bin/env python3
"""Is there a plan of closed coverage walks no longer than L from the given starts? An exact check by CP-SAT.

Runs inside the venv that scripts/bench-offline creates (build/venv-ortools, ortools 9.x from PyPI). Used in
docs/benchmarks.md (issue 15) to tell a weak lower bound from a weak planner on small maps.

The model is time-expanded: robot i is at exactly one cell at each step t = 0..L, starts and ends at its start,
and moves to a grid neighbour or stays between two steps (staying makes "at most L" moves). It is only ever at
cells within min(t, L - t) of its start. Every cell reachable from a start must be occupied by some robot at some
step. A solution is a plan whose longest closed walk has at most L moves. INFEASIBLE proves that no such plan
exists, so L + 2 is a lower bound on the optimum (closed walks on a grid have even length).

usage: cover_feasibility_cpsat.py --map MAP (--starts V1,V2,.. | --plan PLAN.json) --length L
                                  [--time-limit S] [--workers K] [--out PLAN.json]
prints one JSON object: status (FEASIBLE, INFEASIBLE or UNKNOWN), length, robots, cells, variables, wall_s, and
for a solution the walks' lengths, longest first; --out writes the walks as {"robots": [{"path": [...]}, ...]}.
Exit codes: 0 answered (any status), 2 bad input.
"""
import argparse
import collections
import json
import os
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ in scripts/ from the import below
from bench_ortools import bfs, load_grid  # noqa: E402  (the grid loader and BFS of the OR-Tools benchmark)


def fail(message):
    print("error: " + message, file=sys.stderr)
    sys.exit(2)


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.usage = ("%(prog)s [-h] --map MAP (--starts V1,V2,.. | --plan PLAN.json) --length L [--time-limit S] "
                    "[--workers K] [--out PLAN.json]")
    parser.add_argument("--map", help="map file (thesis text grid or Moving AI .map); required")
    parser.add_argument("--starts", help="comma-separated vertex ids row*width+col, one per robot")
    parser.add_argument("--plan", help="a `coverage plan` result JSON whose walks' first cells are the starts")
    parser.add_argument("--length", type=int, help="the walk length L to check [moves], >= 0; required")
    parser.add_argument("--time-limit", type=float, default=600.0, help="solver time limit [s] (default 600)")
    parser.add_argument("--workers", type=int, default=1, help="CP-SAT search workers (default 1)")
    parser.add_argument("--out", help="where to write the walks of a solution")
    args, unknown = parser.parse_known_args()
    if unknown:  # before the check of the required options, so that a typo is named as such
        parser.error("unrecognized arguments: %s" % " ".join(unknown))
    missing = [name for name in ("map", "length") if getattr(args, name) is None]
    if missing:
        parser.error("the following arguments are required: %s" % ", ".join("--" + name for name in missing))
    if (args.starts is None) == (args.plan is None):
        fail("give exactly one of --starts and --plan")
    if args.length < 0:
        fail("--length must be >= 0, got %d" % args.length)
    if not args.time_limit > 0:
        fail("--time-limit must be positive, got %s" % args.time_limit)
    if args.workers < 1:
        fail("--workers must be >= 1, got %d" % args.workers)
    return args


def read_starts(args, width, height, free):
    if args.plan is not None:
        try:
            with open(args.plan) as f:
                starts = [robot["path"][0] for robot in json.load(f)["robots"]]
        except (OSError, ValueError, KeyError, IndexError, TypeError) as e:
            fail("--plan %s: cannot read the robots' walks (%s)" % (args.plan, e))
    else:
        try:
            starts = [int(s) for s in args.starts.split(",")]
        except ValueError:
            fail("--starts: expected comma-separated integers, got '%s'" % args.starts)
    if not starts:
        fail("no robots")
    for s in starts:
        r, c = divmod(s, width) if isinstance(s, int) and s >= 0 else (-1, -1)
        if not (0 <= r < height and free[r][c]):
            fail("start %s is not a free cell of %s" % (s, args.map))
    return starts


def build_model(cp_model, width, height, free, starts, length):
    model = cp_model.CpModel()
    occupied = collections.defaultdict(list)  # cell -> its (robot, step) variables
    at = []  # per robot: (step, cell) -> variable
    reach = set()
    for start in starts:
        dist = bfs(width, height, free, start)
        reach |= set(dist)
        x = {}
        for t in range(length + 1):
            cells = [v for v, d in dist.items() if d <= min(t, length - t)]
            for v in cells:
                x[t, v] = model.NewBoolVar("")
                occupied[v].append(x[t, v])
            model.AddExactlyOne([x[t, v] for v in cells])
        model.Add(x[0, start] == 1)
        model.Add(x[length, start] == 1)
        for (t, v), var in x.items():
            if t == 0:
                continue
            c = v % width
            around = (v, v - width, v + width, v - 1 if c > 0 else -1, v + 1 if c + 1 < width else -1)
            before = [x[t - 1, u] for u in around if (t - 1, u) in x]  # stay, or come from a grid neighbour
            model.AddBoolOr(before).OnlyEnforceIf(var)
        at.append(x)
    for v in reach - set(starts):
        model.AddBoolOr(occupied[v])
    return model, at, len(reach)


def main():
    args = parse_args()
    if not os.path.isfile(args.map):
        fail("--map %s: no such file" % args.map)
    try:
        width, height, free = load_grid(args.map)
    except (OSError, ValueError, IndexError) as e:
        fail("--map %s: cannot read the grid (%s)" % (args.map, e))
    starts = read_starts(args, width, height, free)
    try:  # imported only now, so that --help and argument errors work outside the OR-Tools venv
        from ortools.sat.python import cp_model
    except ImportError as e:
        fail("cannot import OR-Tools (%s); run this in build/venv-ortools (scripts/bench-offline c creates it)" % e)
    begin = time.monotonic()
    model, at, cells = build_model(cp_model, width, height, free, starts, args.length)
    solver = cp_model.CpSolver()
    solver.parameters.max_time_in_seconds = args.time_limit
    solver.parameters.num_workers = args.workers
    status = solver.Solve(model)
    result = {"status": {cp_model.OPTIMAL: "FEASIBLE", cp_model.FEASIBLE: "FEASIBLE",
                         cp_model.INFEASIBLE: "INFEASIBLE"}.get(status, "UNKNOWN"),
              "length": args.length, "robots": len(starts), "cells": cells,
              "variables": sum(len(x) for x in at), "wall_s": round(time.monotonic() - begin, 1)}
    if result["status"] == "FEASIBLE":
        walks = []
        for x in at:
            walk = []
            for t in range(args.length + 1):
                cell = next(v for (step, v), var in x.items() if step == t and solver.Value(var))
                if not walk or walk[-1] != cell:
                    walk.append(cell)
            walks.append(walk)
        result["walk_lengths"] = sorted((len(w) - 1 for w in walks), reverse=True)
        if args.out:  # written whole or not at all
            scratch = args.out + ".part"
            with open(scratch, "w") as f:
                json.dump({"robots": [{"path": w} for w in walks]}, f)
            os.replace(scratch, args.out)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
