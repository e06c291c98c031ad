#!/usr/bin/python3
"""rostest checker of a field_emulated.launch run (issue 12): waits for ~report (written by field_bridge), then
verifies the coverage report of interfaces.md (as report_checker.py / offline_report_checker.py do: walks from the
starts over free cells, coverage, metrics true to the paths) and the "field" link figures, and reads the
emulators' event files (SUMMARY_PREFIX_emulator_I.json).
Private params: ~report, ~map, ~robots, ~starts, ~coverage (online | offline), ~algorithm, ~min_visits (1),
~wait (wall s, default 240), ~summary_prefix, ~expect_lost (comma list of robots whose link is cut: reported lost,
failed and replanned by kernelNode, landed by the emulator's own failsafe), ~expect_failure (a text the failure
reason must contain: then the run must end by the bridge with ended_by field_failure and no coverage),
~expect_faults (true: the link figures must show lost frames and drops by duplicate or out_of_order)."""
import json
import os
import sys
import unittest

import rospy

from report_checks import (VisibleSkips, assert_metrics_match_paths, assert_walks_from_starts, load_free_cells,
                           parse_starts, run_checker, visit_counts, wait_for_report)

PKG = 'swarm_coverage'
CAUSES = ['duplicate', 'foreign_sysid', 'malformed', 'other_target', 'out_of_order', 'truncated']


class FieldReportTest(VisibleSkips, unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('field_report_checker', anonymous=True)
        cls.report_path = rospy.get_param('~report')
        cls.map_path = rospy.get_param('~map')
        cls.robots = int(rospy.get_param('~robots'))
        cls.starts = parse_starts(rospy.get_param('~starts', ''))
        cls.coverage = rospy.get_param('~coverage')
        cls.algorithm = rospy.get_param('~algorithm', '')
        cls.min_visits = int(rospy.get_param('~min_visits', 1))
        cls.summary_prefix = rospy.get_param('~summary_prefix', '')
        cls.expect_lost = sorted(parse_starts(rospy.get_param('~expect_lost', '')))
        cls.expect_failure = rospy.get_param('~expect_failure', '')
        cls.expect_faults = bool(rospy.get_param('~expect_faults', False))
        cls.report = wait_for_report(cls.report_path, float(rospy.get_param('~wait', 240.0)))
        cls.width, cls.height, cls.free = load_free_cells(cls.map_path)

    def setUp(self):
        self.assertIsNotNone(self.report, 'no report was written to %s' % self.report_path)

    def summary(self, robot):
        path = '%s_emulator_%d.json' % (self.summary_prefix, robot)
        self.assertTrue(os.path.exists(path), path)
        with open(path) as f:
            return json.load(f)

    def test_header(self):
        r = self.report
        self.assertEqual(r['map']['width'], self.width)
        self.assertEqual(r['map']['height'], self.height)
        if self.expect_failure:
            self.assertFalse(r['coverage']['complete'])
            self.assertEqual(r['ended_by'], 'field_failure')
            return
        self.assertEqual(r['map']['free_cells'], len(self.free))
        self.assertTrue(r['coverage']['complete'])
        self.assertEqual(r['ended_by'], 'coverage')
        self.assertEqual(r['sim']['kind'], 'field')
        self.assertGreater(r['sim']['wall_time_s'], 5.0)
        if self.algorithm:
            self.assertEqual(r['algorithm'], self.algorithm)

    def test_paths_are_walks_from_the_starts(self):
        assert_walks_from_starts(self, self.report, self.robots, self.starts, self.free, self.width)

    def test_every_free_cell_covered(self):
        if self.expect_failure:
            self.skip('the run was stopped by the field layer (test_failure_is_reported checks why)')
        visits = visit_counts(self.report)
        short = sorted(v for v in self.free if visits.get(v, 0) < (self.min_visits if self.coverage == 'online'
                                                                  else 1))
        self.assertEqual(short, [], 'free cells visited too few times')

    def test_metrics_match_paths(self):
        assert_metrics_match_paths(self, self.report)

    def test_link_figures(self):
        f = self.report['field']
        self.assertEqual(sorted(f['dropped']), CAUSES)
        self.assertEqual(len(f['vehicles']), self.robots)
        self.assertGreater(f['datagrams_received'], 10 * self.robots)
        self.assertEqual(f['datagrams_received'], sum(v['link']['datagrams'] for v in f['vehicles']))
        for cause in CAUSES:
            self.assertEqual(f['dropped'][cause], sum(v['link']['dropped'][cause] for v in f['vehicles']), cause)
        for v in f['vehicles']:  # the coverage nodes never send a vehicle in the plan a target outside the map
            if v['phase'] == 'ended':  # (a failed robot's quadOffline holds where it stands: on the ground)
                self.assertEqual(v['refused_targets'], 0, 'vehicle %d' % v['robot'])
        # nothing but the emulators talks on these ports, and pymavlink frames every datagram whole
        for cause in ('malformed', 'truncated', 'foreign_sysid', 'other_target'):
            self.assertEqual(f['dropped'][cause], 0, cause)
        if self.expect_faults:
            self.assertGreater(sum(v['link']['gaps'] for v in f['vehicles']), 0, 'no frame was lost')
            self.assertGreater(f['dropped']['duplicate'] + f['dropped']['out_of_order'], 0)
        elif not self.expect_lost:
            self.assertEqual(f['dropped']['duplicate'] + f['dropped']['out_of_order'], 0)

    def test_lost_vehicles(self):
        f = self.report['field']
        self.assertEqual(f['vehicles_lost'], len(self.expect_lost))
        self.assertEqual(sorted(v['robot'] for v in f['vehicles'] if v['lost']), self.expect_lost)
        if self.expect_failure:
            return
        if self.coverage == 'offline':
            failed = sorted(x['robot'] for x in self.report['failures'])
            self.assertEqual(failed, self.expect_lost)
            for x in self.report['failures']:
                self.assertIn('field link lost', x['reason'])
            if self.expect_lost:
                self.assertGreaterEqual(self.report['replans'], 1)
        for v in f['vehicles']:
            if v['robot'] not in self.expect_lost:
                self.assertEqual(v['end_action'], 'accepted', 'vehicle %d was not landed at the end' % v['robot'])

    def test_emulated_vehicles(self):
        if not self.summary_prefix:
            self.skip('no ~summary_prefix given')
        for robot in range(self.robots):
            s = self.summary(robot)
            self.assertFalse(s['crashed'], 'vehicle %d crashed' % robot)
            if self.expect_failure:
                continue
            self.assertGreater(s['max_height'], 0.5, 'vehicle %d never took off' % robot)
            if robot in self.expect_lost:
                events = [e['event'] for e in s['events']]
                self.assertIn('failsafe', events)
                self.assertTrue(s['landed_by_failsafe'], 'vehicle %d did not land by its failsafe: %s' % (robot,
                                                                                                       events))
                self.assertGreater(s['link']['out']['cut'], 0)

    def test_failure_is_reported(self):
        if not self.expect_failure:
            self.skip('no ~expect_failure given')
        reason = ' '.join(self.report['failures'])
        self.assertIn(self.expect_failure, reason)
        self.assertIn('MAV_RESULT_DENIED', reason)
        self.assertIn('STATUSTEXT', reason)


if __name__ == '__main__':
    run_checker(PKG, 'field_report', FieldReportTest, sys.argv)
