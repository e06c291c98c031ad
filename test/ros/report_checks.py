"""Checks shared by the rostest report checkers (report_checker.py, bullet_report_checker.py,
offline_report_checker.py): the result JSON of interfaces.md against the map it was run on; the header test
they share (ReportHeaderTests); and run_checker, which makes skipped checks visible."""
import json
import math
import os
import struct
import sys
import time
import xml.etree.ElementTree as ET
import zlib

XML_OUTPUT_FLAG = '--gtest_output=xml:'  # how rostest passes the result file to a test node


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


PNG_SIGNATURE = b'\x89PNG\r\n\x1a\n'


def png_size_and_distinct_bytes(path):
    """(width, height, number of distinct bytes in the decompressed image data) of a PNG file."""
    with open(path, 'rb') as f:
        data = f.read()
    if not data.startswith(PNG_SIGNATURE):
        raise ValueError('%s is not a PNG' % path)
    pos = len(PNG_SIGNATURE)
    width = height = None
    idat = b''
    while pos + 8 <= len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b'IHDR':
            width, height = struct.unpack('>II', body[:8])
        elif kind == b'IDAT':
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    return width, height, len(set(raw))


def assert_map_header(test, report, width, height, free):
    """"map" says the width, height and free-cell count of the map the run was checked against."""
    test.assertEqual(report['map']['width'], width)
    test.assertEqual(report['map']['height'], height)
    test.assertEqual(report['map']['free_cells'], len(free))


def assert_sim_figures(test, report, kind):
    """The "sim" object: `kind` (kinematic | bullet), no collisions, positive sim and wall times and
    real_time_factor = sim / wall. With bullet the sim time must also be physical: flying one cell (1 m) takes
    the controller well over 0.3 s."""
    sim = report['sim']
    test.assertEqual(sim['kind'], kind)
    test.assertEqual(sim['collisions'], 0)
    test.assertGreater(sim['sim_time_s'], 0.0)
    test.assertGreater(sim['wall_time_s'], 0.0)
    test.assertAlmostEqual(sim['real_time_factor'], sim['sim_time_s'] / sim['wall_time_s'], places=6)
    if kind == 'bullet':
        moves = max(len(rb['path']) - 1 for rb in report['robots'])
        test.assertGreater(sim['sim_time_s'], 0.3 * moves)


HOVER_POWER_W = 79.48  # Multirotor::inducedPower() of the default vehicle hovering (test/sim/multirotor_test.cpp)


def assert_physical_measures(test, report, kind):
    """Issue 13's physical measures: every robot's distance_m, flown from its poses, is at least half its moves
    (1 m cells; the arrival tolerance cuts corners); a complete run says when it became complete, within the run;
    with bullet every robot's rotor energy lies between half the hover power and the full-thrust power (about
    208 W) times the sim time."""
    for rb in report['robots']:
        test.assertIn('distance_m', rb, 'robot %d has no distance_m' % rb['id'])
        test.assertGreaterEqual(rb['distance_m'], 0.5 * (len(rb['path']) - 1), 'robot %d' % rb['id'])
    sim_time = report['sim']['sim_time_s']
    if report['coverage']['complete']:
        completion = report['coverage'].get('completion_time_s')
        test.assertIsNotNone(completion, 'a complete run without coverage.completion_time_s')
        test.assertGreater(completion, 0.0)
        test.assertLessEqual(completion, sim_time + 1.0)
    if kind == 'bullet':
        for rb in report['robots']:
            test.assertIn('energy_j', rb, 'robot %d has no energy_j' % rb['id'])
            test.assertGreaterEqual(rb['energy_j'], 0.5 * HOVER_POWER_W * sim_time, 'robot %d' % rb['id'])
            test.assertLessEqual(rb['energy_j'], 210.0 * sim_time, 'robot %d' % rb['id'])


def assert_images_are_pictures(test, report, min_side):
    """"images" lists top_view.png, perspective_view.png and heat_map.png, each an existing PNG of at least
    min_side pixels a side whose pixels are not all one colour."""
    images = report.get('images')
    test.assertIsNotNone(images, 'the report lists no images (%s)' % report.get('images_error'))
    test.assertEqual(sorted(os.path.basename(p) for p in images),
                     ['heat_map.png', 'perspective_view.png', 'top_view.png'])
    for path in images:
        test.assertTrue(os.path.isfile(path), path)
        test.assertGreater(os.path.getsize(path), 0, path)
        width, height, distinct = png_size_and_distinct_bytes(path)
        test.assertGreaterEqual(min(width, height), min_side, path)
        test.assertGreater(distinct, 2, '%s is a blank picture' % path)


class VisibleSkips(object):
    """Mixin of a checker's unittest.TestCase: skip(reason) skips the running test (unittest's skipTest) and
    records it for run_checker, because rosunit's XML runner reports a skipped test as passed."""
    skipped = []  # (test method, reason) of every skip(), in order

    def skip(self, reason):
        VisibleSkips.skipped.append((self._testMethodName, reason))
        self.skipTest(reason)


class ReportHeaderTests(VisibleSkips):
    """The header test every report checker runs. The TestCase's setUpClass sets: report, width, height, free
    (of the map), algorithm ('' = not given: skipped), min_visits, ended_by, sim ('kinematic' | 'bullet') and
    header_extras (top-level key -> expected value, e.g. rejected_updates 0)."""

    def test_header_fields(self):
        r = self.report
        assert_map_header(self, r, self.width, self.height, self.free)
        self.assertEqual(r['coverage']['min_visits'], self.min_visits)
        self.assertEqual(r['ended_by'], self.ended_by)
        for key, value in sorted(self.header_extras.items()):
            self.assertEqual(r[key], value, key)
        assert_sim_figures(self, r, self.sim)

    def test_physical_measures(self):
        assert_physical_measures(self, self.report, self.sim)

    def test_algorithm(self):
        if not self.algorithm:
            self.skip('no ~algorithm given: the launch file\'s default planner is not checked')
        self.assertEqual(self.report['algorithm'], self.algorithm)


def _mark_skips_in_xml(path, skipped):
    """Adds <skipped message=reason/> to the skipped testcases of the JUnit file `path` and a skipped count to
    its testsuite (catkin_test_results counts it)."""
    tree = ET.parse(path)
    suite = tree.getroot()
    reasons = dict(skipped)
    marked = 0
    for case in suite.iter('testcase'):
        reason = reasons.get(case.get('name'))
        if reason is not None:
            ET.SubElement(case, 'skipped', {'message': reason})
            marked += 1
    suite.set('skipped', str(marked))
    tree.write(path, encoding='utf-8', xml_declaration=True)


def run_checker(package, test_name, case, argv):
    """rostest.rosrun(package, test_name, case, argv), then shows the tests that case.skip()ped: one line
    "SKIPPED <test>: <reason>" each on stdout, and <skipped> entries in the result XML."""
    import rostest
    try:
        rostest.rosrun(package, test_name, case, argv)
    finally:
        for name, reason in VisibleSkips.skipped:
            print('SKIPPED %s.%s: %s' % (case.__name__, name, reason))
        sys.stdout.flush()
        results = [a[len(XML_OUTPUT_FLAG):] for a in argv if a.startswith(XML_OUTPUT_FLAG)]
        if VisibleSkips.skipped and results and os.path.isfile(results[0]):
            _mark_skips_in_xml(results[0], VisibleSkips.skipped)
