#!/usr/bin/python3
"""rostest checker of an online run flown in the Bullet simulator (sim:=bullet): waits for ~report, then verifies
the result JSON (interfaces.md) against ~map (a thesis text grid): ended by coverage, complete, every path a walk
of 4-neighbours over free cells from its start, metrics true to the paths; "sim" says bullet with consistent
figures and no collisions; "images" lists top_view.png, perspective_view.png and heat_map.png, each an existing
PNG of at least ~min_image_side pixels a side whose pixels are not all one colour.
Private params: ~report, ~map, ~robots, ~min_visits, ~algorithm, ~starts (comma list), ~wait (wall s, 60),
~min_image_side (64)."""
import os
import struct
import sys
import unittest
import zlib

import rospy
import rostest

from report_checks import (assert_metrics_match_paths, assert_walks_from_starts, load_free_cells, parse_starts,
                           visit_counts, wait_for_report)

PKG = 'swarm_coverage'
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


class BulletRunTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('bullet_report_checker', anonymous=True)
        cls.report_path = rospy.get_param('~report')
        cls.map_path = rospy.get_param('~map')
        cls.robots = int(rospy.get_param('~robots'))
        cls.min_visits = int(rospy.get_param('~min_visits', 1))
        cls.algorithm = rospy.get_param('~algorithm')
        cls.min_side = int(rospy.get_param('~min_image_side', 64))
        cls.starts = parse_starts(rospy.get_param('~starts', ''))
        cls.report = wait_for_report(cls.report_path, float(rospy.get_param('~wait', 60.0)))
        cls.width, cls.height, cls.free = load_free_cells(cls.map_path)

    def setUp(self):
        self.assertIsNotNone(self.report, 'no report was written to %s' % self.report_path)

    def test_ended_by_complete_coverage(self):
        r = self.report
        self.assertEqual(r['ended_by'], 'coverage')
        self.assertTrue(r['coverage']['complete'])
        self.assertEqual(r['coverage']['min_visits'], self.min_visits)
        self.assertEqual(r['algorithm'], self.algorithm)
        self.assertEqual(r['map']['free_cells'], len(self.free))
        self.assertEqual(r['rejected_updates'], 0)

    def test_sim_figures(self):
        sim = self.report['sim']
        self.assertEqual(sim['kind'], 'bullet')
        self.assertEqual(sim['collisions'], 0)
        self.assertGreater(sim['sim_time_s'], 0.0)
        self.assertGreater(sim['wall_time_s'], 0.0)
        self.assertAlmostEqual(sim['real_time_factor'], sim['sim_time_s'] / sim['wall_time_s'], places=6)
        # flying one cell (1 m) takes the controller well over 0.3 s: the sim time is physical, not a tick count
        moves = max(len(rb['path']) - 1 for rb in self.report['robots'])
        self.assertGreater(sim['sim_time_s'], 0.3 * moves)

    def test_paths_are_walks_from_the_starts(self):
        assert_walks_from_starts(self, self.report, self.robots, self.starts, self.free, self.width)
        visits = visit_counts(self.report)
        self.assertEqual(sorted(v for v in self.free if visits.get(v, 0) < self.min_visits), [])

    def test_metrics_match_paths(self):
        assert_metrics_match_paths(self, self.report)
        m = self.report['metrics']
        self.assertLessEqual(m['lower_bound'], m['max_length'])

    def test_images_are_pictures(self):
        images = self.report.get('images')
        self.assertIsNotNone(images, 'the report lists no images (%s)' % self.report.get('images_error'))
        self.assertEqual(sorted(os.path.basename(p) for p in images),
                         ['heat_map.png', 'perspective_view.png', 'top_view.png'])
        for path in images:
            self.assertTrue(os.path.isfile(path), path)
            self.assertGreater(os.path.getsize(path), 0, path)
            width, height, distinct = png_size_and_distinct_bytes(path)
            self.assertGreaterEqual(min(width, height), self.min_side, path)
            self.assertGreater(distinct, 2, '%s is a blank picture' % path)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'bullet_run', BulletRunTest, sys.argv)
