"""Checks shared by the rostest report checkers (report_checker.py, bullet_report_checker.py,
offline_report_checker.py): the result JSON of interfaces.md against the map it was run on."""
import json
import math
import os
import time


def load_free_cells(path):
    """(width, height, set of free vertex ids) of a thesis text grid (0 free, 1 blocked; row 0 = first line)."""
    with open(path) as f:
        rows = [[int(tok) for tok in line.split()] for line in f if line.strip()]
    width = len(rows[0])
    free = {r * width + c for r in range(len(rows)) for c in range(width) if rows[r][c] == 0}
    return width, len(rows), free


def parse_starts(text):
    """The vertex ids of a comma list ('' -> [])."""
    text = str(text)
    return [int(s) for s in text.split(',')] if text else []


def wait_for_report(path, wait_s):
    """The report at `path` once it exists (polling for up to `wait_s` wall seconds), or None."""
    deadline = time.time() + wait_s
    while not os.path.exists(path) and time.time() < deadline:
        time.sleep(0.1)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def adjacent(u, v, width):
    """True when cells u and v are 4-neighbours on a grid `width` cells wide."""
    ru, cu = divmod(u, width)
    rv, cv = divmod(v, width)
    return abs(ru - rv) + abs(cu - cv) == 1


def assert_walks_from_starts(test, report, robots, starts, free, width):
    """Robots 0..robots-1 in order; each path non-empty, starting at its robot's start (= `starts`, one per robot
    or one for all, when given), over free cells, each step to a 4-neighbour."""
    test.assertEqual([rb['id'] for rb in report['robots']], list(range(robots)))
    for rb in report['robots']:
        path = rb['path']
        test.assertGreaterEqual(len(path), 1)
        test.assertEqual(path[0], rb['start'])
        if starts:
            test.assertEqual(rb['start'], starts[rb['id']] if len(starts) > 1 else starts[0])
        for v in path:
            test.assertIn(v, free, 'robot %d visits %d, not a free cell' % (rb['id'], v))
        for u, v in zip(path, path[1:]):
            test.assertTrue(adjacent(u, v, width), 'robot %d jumps %d -> %d' % (rb['id'], u, v))


def visit_counts(report):
    """Visits per vertex over all paths (a start counts as a visit)."""
    visits = {}
    for rb in report['robots']:
        for v in rb['path']:
            visits[v] = visits.get(v, 0) + 1
    return visits


def assert_metrics_match_paths(test, report):
    """max_length, total_length and std_length (population) recomputed from the paths."""
    lengths = [len(rb['path']) - 1 for rb in report['robots']]
    m = report['metrics']
    test.assertEqual(m['max_length'], max(lengths))
    test.assertEqual(m['total_length'], sum(lengths))
    mean = sum(lengths) / len(lengths)
    test.assertAlmostEqual(m['std_length'], math.sqrt(sum((l - mean) ** 2 for l in lengths) / len(lengths)),
                           places=9)
