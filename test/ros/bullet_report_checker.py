#!/usr/bin/python3
"""rostest checker of an online run flown in the Bullet simulator (sim:=bullet): waits for ~report, then verifies
the result JSON (interfaces.md) against ~map (a thesis text grid): ended by coverage, complete, every path a walk
of 4-neighbours over free cells from its start, metrics true to the paths; "sim" says bullet with consistent
figures and no collisions; "images" lists top_view.png, perspective_view.png and heat_map.png, each an existing
PNG of at least ~min_image_side pixels a side whose pixels are not all one colour.
Private params: ~report, ~map, ~robots, ~min_visits, ~algorithm, ~starts (comma list), ~wait (wall s, 60),
~min_image_side (64)."""
import sys
import unittest

import rospy

from report_checks import (ReportHeaderTests, assert_images_are_pictures, assert_metrics_match_paths,
                           assert_walks_from_starts, load_free_cells, parse_starts, run_checker, visit_counts,
                           wait_for_report)

PKG = 'swarm_coverage'


class BulletRunTest(ReportHeaderTests, unittest.TestCase):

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
        cls.ended_by = 'coverage'
        cls.sim = 'bullet'
        cls.header_extras = {'rejected_updates': 0}

    def setUp(self):
        self.assertIsNotNone(self.report, 'no report was written to %s' % self.report_path)

    def test_complete(self):
        self.assertTrue(self.report['coverage']['complete'])

    def test_paths_are_walks_from_the_starts(self):
        assert_walks_from_starts(self, self.report, self.robots, self.starts, self.free, self.width)
        visits = visit_counts(self.report)
        self.assertEqual(sorted(v for v in self.free if visits.get(v, 0) < self.min_visits), [])

    def test_metrics_match_paths(self):
        assert_metrics_match_paths(self, self.report)
        m = self.report['metrics']
        self.assertLessEqual(m['lower_bound'], m['max_length'])

    def test_images_are_pictures(self):
        assert_images_are_pictures(self, self.report, self.min_side)


if __name__ == '__main__':
    run_checker(PKG, 'bullet_run', BulletRunTest, sys.argv)
