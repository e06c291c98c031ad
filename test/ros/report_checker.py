#!/usr/bin/python3
"""rostest checker of an online run's result JSON (interfaces.md "Result JSON"): waits for ~report to appear,
then verifies it against the map in ~map (a thesis text grid): complete coverage, every path a walk of
4-neighbours over free cells starting at the robot's start, every free cell visited >= min_visits times, and
metrics true to the paths. Private params: ~report, ~map, ~robots, ~min_visits, ~algorithm, ~starts (comma
list, optional), ~wait (wall seconds to wait for the report, default 60), ~ended_by ("coverage", the default,
or "timeout": then the run must have ended by the monitor's ~timeout with incomplete coverage, and only the
walks and metrics are checked), ~short_robot and ~max_moves (optional: that robot's walk has at most max_moves
moves, e.g. a robot killed mid-run)."""
import sys
import unittest

import rospy

from report_checks import (ReportHeaderTests, assert_metrics_match_paths, assert_walks_from_starts, load_free_cells,
                           parse_starts, run_checker, visit_counts, wait_for_report)

PKG = 'swarm_coverage'


class OnlineReportTest(ReportHeaderTests, unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('report_checker', anonymous=True)
        cls.report_path = rospy.get_param('~report')
        cls.map_path = rospy.get_param('~map')
        cls.robots = int(rospy.get_param('~robots'))
        cls.min_visits = int(rospy.get_param('~min_visits', 1))
        cls.algorithm = rospy.get_param('~algorithm')
        cls.starts = parse_starts(rospy.get_param('~starts', ''))
        cls.ended_by = rospy.get_param('~ended_by', 'coverage')
        cls.short_robot = int(rospy.get_param('~short_robot', -1))
        cls.max_moves = int(rospy.get_param('~max_moves', -1))
        cls.report = wait_for_report(cls.report_path, float(rospy.get_param('~wait', 60.0)))
        cls.width, cls.height, cls.free = load_free_cells(cls.map_path)
        cls.sim = 'kinematic'
        cls.header_extras = {'rejected_updates': 0}

    def setUp(self):
        self.assertIsNotNone(self.report, 'no report was written to %s' % self.report_path)

    def test_complete(self):
        self.assertEqual(self.report['coverage']['complete'], self.ended_by == 'coverage')

    def test_paths_are_walks_from_the_starts(self):
        assert_walks_from_starts(self, self.report, self.robots, self.starts, self.free, self.width)

    def test_short_robot(self):
        if self.short_robot < 0:
            self.skip('no ~short_robot given: every robot runs to the end')
        moves = len(self.report['robots'][self.short_robot]['path']) - 1
        self.assertLessEqual(moves, self.max_moves, 'robot %d kept going' % self.short_robot)
        others = [len(rb['path']) - 1 for rb in self.report['robots'] if rb['id'] != self.short_robot]
        self.assertGreater(max(others), moves, 'the other robots did not take over')

    def test_every_free_cell_covered(self):
        if self.ended_by != 'coverage':
            self.skip('the run ended by %s: coverage is incomplete (test_complete checks that)' % self.ended_by)
        visits = visit_counts(self.report)
        under = sorted(v for v in self.free if visits.get(v, 0) < self.min_visits)
        self.assertEqual(under, [], 'cells visited fewer than %d times' % self.min_visits)

    def test_metrics_match_paths(self):
        assert_metrics_match_paths(self, self.report)
        m = self.report['metrics']
        if self.report['coverage']['complete']:  # a bound on complete coverage only
            self.assertLessEqual(m['lower_bound'], m['max_length'])
        # the visit-count half of the bound, computed here independently
        n = self.robots
        needed = self.min_visits * len(self.free) - n
        self.assertGreaterEqual(m['lower_bound'], max(0, -(-needed // n)))
        self.assertTrue(m['lower_bound_kind'].startswith('open-walk: '), m['lower_bound_kind'])  # online_lower_bound.h


if __name__ == '__main__':
    run_checker(PKG, 'online_report', OnlineReportTest, sys.argv)
