#!/usr/bin/env python3
"""Min-max coverage with Google OR-Tools' routing solver, for benchmark (c) of docs/benchmarks.md.

Runs inside the venv that scripts/bench-offline creates (build/venv-ortools, ortools 9.x from PyPI).

The model is the min-max VRP of thesis ch. 4 (eqs. 4.1-4.3): nodes = the free cells reachable from the starts,
arc cost = BFS shortest-path distance in moves (4-connected grid), vehicle i starts and ends at its start cell
(one shared depot or one per vehicle), a "Distance" dimension with a large global span cost coefficient (the
span is the longest route, since every route starts at cumul 0) and the arc costs as tie-breaker; first solution
PATH_CHEAPEST_ARC, then GUIDED_LOCAL_SEARCH until the time limit. A route's length is the sum of BFS distances
along it, i.e. the length of the closed walk that connects its cells by shortest paths, the same quantity as
`coverage plan`'s max_length.

usage: bench_ortools.py --map MAP --starts V1,V2,.. --time-limit S [--first-solution NAME]
(NAME: a routing_enums_pb2.FirstSolutionStrategy name; the benchmark uses the default PATH_CHEAPEST_ARC)
prints one JSON object: max_length, total_length, vertices, vehicles, time_limit_s, wall_s, status.
"""
import argparse
import collections
import json
import sys
import time


def load_grid(path):
    """Returns (width, height, free) for a thesis text grid (0 free, 1 blocked) or a Moving AI .map file."""
    with open(path) as f:
        lines = [line.rstrip("\n") for line in f]
    if lines and lines[0].startswith("type"):
        height = int(lines[1].split()[1])
        width = int(lines[2].split()[1])
        rows = lines[4:4 + height]
        free = [[c in ".GS" for c in row[:width]] for row in rows]
        return width, height, free
    rows = [line.split() for line in lines if line.strip() and not line.lstrip().startswith("#")]
    free = [[tok == "0" for tok in row] for row in rows]
    return len(free[0]), len(free), free


def bfs(width, height, free, source):
    dist = {source: 0}
    queue = collections.deque([source])
    while queue:
        v = queue.popleft()
        r, c = divmod(v, width)
        for nr, nc in ((r - 1, c), (r, c - 1), (r, c + 1), (r + 1, c)):
            if 0 <= nr < height and 0 <= nc < width and free[nr][nc]:
                u = nr * width + nc
                if u not in dist:
                    dist[u] = dist[v] + 1
                    queue.append(u)
    return dist


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.usage = "%(prog)s [-h] --map MAP --starts V1,V2,.. --time-limit S [--first-solution NAME]"
    parser.add_argument("--map", help="map file (thesis text grid or Moving AI .map); required")
    parser.add_argument("--starts", help="comma-separated vertex ids row*width+col, one per vehicle; required")
    parser.add_argument("--time-limit", type=float, help="solver time limit [s]; required")
    parser.add_argument("--first-solution", default="PATH_CHEAPEST_ARC",
                        help="FirstSolutionStrategy name (default PATH_CHEAPEST_ARC)")
    args, unknown = parser.parse_known_args()
    if unknown:  # before the check of the required options, so that a typo is named as such
        parser.error("unrecognized arguments: %s" % " ".join(unknown))
    missing = [name for name in ("map", "starts", "time_limit") if getattr(args, name) is None]
    if missing:
        parser.error("the following arguments are required: %s"
                     % ", ".join("--" + name.replace("_", "-") for name in missing))
    try:  # imported only now, so that --help and argument errors work outside the OR-Tools venv
        from ortools.constraint_solver import pywrapcp, routing_enums_pb2
    except ImportError as e:
        print("error: cannot import OR-Tools (%s); run this in build/venv-ortools (scripts/bench-offline c "
              "creates it)" % e, file=sys.stderr)
        return 2

    begin = time.monotonic()
    width, height, free = load_grid(args.map)
    starts = [int(s) for s in args.starts.split(",")]
    reach = bfs(width, height, free, starts[0])
    vertices = sorted(reach)  # cells reachable from the starts (all starts are in one component)
    index_of = {v: i for i, v in enumerate(vertices)}
    matrix = []
    for v in vertices:
        d = bfs(width, height, free, v)
        matrix.append([d[u] for u in vertices])

    depots = [index_of[s] for s in starts]
    manager = pywrapcp.RoutingIndexManager(len(vertices), len(starts), depots, depots)
    routing = pywrapcp.RoutingModel(manager)

    def distance(from_index, to_index):
        return matrix[manager.IndexToNode(from_index)][manager.IndexToNode(to_index)]

    # The matrix is evaluated in C++ (a Python callback is several times slower and, at a 2 s limit, left the
    # first solution with every cell on one vehicle in our trials).
    transit = routing.RegisterTransitMatrix(matrix)
    routing.SetArcCostEvaluatorOfAllVehicles(transit)
    routing.AddDimension(transit, 0, 10 ** 9, True, "Distance")
    routing.GetDimensionOrDie("Distance").SetGlobalSpanCostCoefficient(1000)

    params = pywrapcp.DefaultRoutingSearchParameters()
    params.first_solution_strategy = getattr(routing_enums_pb2.FirstSolutionStrategy, args.first_solution)
    params.local_search_metaheuristic = routing_enums_pb2.LocalSearchMetaheuristic.GUIDED_LOCAL_SEARCH
    params.time_limit.FromMilliseconds(int(round(args.time_limit * 1000)))
    solve_begin = time.monotonic()
    solution = routing.SolveWithParameters(params)
    solve_s = time.monotonic() - solve_begin

    out = {"map": args.map, "vertices": len(vertices), "vehicles": len(starts), "time_limit_s": args.time_limit,
           "first_solution": args.first_solution}
    if solution is None:
        out.update({"status": "no solution", "max_length": None, "total_length": None})
    else:
        lengths = []
        for vehicle in range(len(starts)):
            index = routing.Start(vehicle)
            length = 0
            while not routing.IsEnd(index):
                nxt = solution.Value(routing.NextVar(index))
                length += distance(index, nxt)
                index = nxt
            lengths.append(length)
        out.update({"status": "ok", "max_length": max(lengths), "total_length": sum(lengths), "lengths": lengths})
    out["solve_s"] = round(solve_s, 3)
    out["wall_s"] = round(time.monotonic() - begin, 3)
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
