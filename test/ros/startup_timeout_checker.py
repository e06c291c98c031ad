#!/usr/bin/python3
"""rostest checker of a run whose swarm never came up completely (issue 11 item 1): the gatekeeper (coverage_monitor
or kernelNode) must end the run after its ~startup_timeout with "ended_by": "startup_timeout", name exactly the robots
that never announced themselves in "not_ready", report incomplete coverage, and the clock must not have run: no
robot moved (every path is its start alone) and the sim time is 0. It also checks that the gatekeeper published
ENDED on run_state with the same robots.

Private params: ~report, ~robots, ~starts (comma list), ~expect_not_ready (comma list of robot ids: never ready),
~expect_never_heard (comma list: never sent a heartbeat at all; default ~expect_not_ready), ~wait (wall seconds to wait
for the report, default 60)."""
import sys
import threading
import unittest

import rospy
from swarm_coverage.msg import RunState

from report_checks import parse_starts, run_checker, wait_for_report

PKG = 'swarm_coverage'


class StartupTimeoutTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('startup_timeout_checker')
        cls.ended = threading.Event()
        cls.states = []

        def on_state(msg):
            cls.states.append(msg)
            if msg.state == RunState.ENDED:
                cls.ended.set()

        cls.sub = rospy.Subscriber('run_state', RunState, on_state)
        cls.report = wait_for_report(rospy.get_param('~report'), float(rospy.get_param('~wait', 60)))
        cls.ended.wait(10.0)

    def setUp(self):
        self.assertIsNotNone(self.report, 'no report appeared')

    def expected(self, name='~expect_not_ready'):
        text = str(rospy.get_param(name, rospy.get_param('~expect_not_ready')))
        return [int(x) for x in text.split(',') if x.strip()]

    def test_ended_by_startup_timeout_naming_the_missing_robots(self):
        self.assertEqual(self.report['ended_by'], 'startup_timeout')
        self.assertEqual(self.report['not_ready'], self.expected())
        self.assertEqual(self.report['never_heard'], self.expected('~expect_never_heard'))  # nodes never started
        self.assertFalse(self.report['coverage']['complete'])

    def test_the_clock_did_not_run(self):
        starts = parse_starts(str(rospy.get_param('~starts', '')))
        robots = int(rospy.get_param('~robots'))
        self.assertEqual(len(self.report['robots']), robots)
        for robot in self.report['robots']:
            self.assertEqual(robot['path'], [starts[robot['id']] if len(starts) > 1 else starts[0]], robot)
        self.assertEqual(self.report['sim']['sim_time_s'], 0.0)

    def test_ended_was_published_on_run_state(self):
        self.assertTrue(self.ended.is_set(), 'no ENDED on run_state: %s' % self.states)
        last = self.states[-1]
        self.assertEqual(last.ended_by, 'startup_timeout')
        self.assertEqual(list(last.not_ready), self.expected())


if __name__ == '__main__':
    run_checker(PKG, 'startup_timeout_checker', StartupTimeoutTest, sys.argv)
