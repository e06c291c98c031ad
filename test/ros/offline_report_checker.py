#!/usr/bin/python3
"""rostest checker of an offline run (kernelNode + quadOffline robots).

Optionally first kills one robot's quadOffline process for real (SIGKILL, pid from the node's XML-RPC API) once
its vehicle has travelled ~kill_after_travel metres. Then waits for ~report to appear and verifies it against the
map in ~map (a thesis text grid): complete coverage, every path a walk of 4-neighbours over free cells from the
robot's start, the surviving robots' paths closed (back at the start), metrics true to the paths, and the
"failures" entries exactly the expected robots.

Private params: ~report, ~map, ~robots, ~starts (comma list, optional), ~algorithm (optional), ~expect_failed
(comma list of robot ids, default none), ~kill_robot (-1: none), ~kill_after_travel [m] (default 1.5),
~wait (wall seconds to wait for the report, default 60), ~sim (kinematic | bullet, default kinematic: with bullet the
"sim" figures must be physical with no collisions and "images" must list the three pictures, see report_checks.py),
~min_image_side (64), ~frame_period_s (0: no video frames expected; else images_dir/frames must hold one PNG
frame per that many seconds of the run's sim time)."""
import math
import os
import signal
import struct
import sys
import threading
import time
import unittest
import xmlrpc.client

import rosgraph
import rosnode
import rospy
from rospy.msg import AnyMsg

from report_checks import (ReportHeaderTests, assert_images_are_pictures, assert_metrics_match_paths,
                           assert_walks_from_starts, load_free_cells, parse_starts, png_size_and_distinct_bytes,
                           run_checker, wait_for_report)

PKG = 'swarm_coverage'


def pose_xy(raw):
    """x, y of a serialised geometry_msgs/PoseStamped (no python geometry_msgs on these machines):
    header = seq uint32, stamp 2 x uint32, frame_id (uint32 length + bytes); then position 3 x float64."""
    (frame_len,) = struct.unpack_from('<I', raw, 12)
    x, y, _ = struct.unpack_from('<3d', raw, 16 + frame_len)
    return x, y


def kill_robot(robot, travel, deadline):
    """SIGKILLs node /quad_<robot>_offline once quad_<robot>/pose has moved `travel` m in x/y; returns its pid."""
    first = []
    moved = threading.Event()

    def on_pose(msg):
        x, y = pose_xy(msg._buff)
        if not first:
            first.append((x, y))
        elif math.hypot(x - first[0][0], y - first[0][1]) >= travel:
            moved.set()

    sub = rospy.Subscriber('quad_%d/pose' % robot, AnyMsg, on_pose)
    if not moved.wait(max(0.0, deadline - time.time())):
        raise RuntimeError('robot %d never travelled %.1f m' % (robot, travel))
    sub.unregister()
    name = '/quad_%d_offline' % robot
    api = rosnode.get_api_uri(rosgraph.Master(rospy.get_name()), name, skip_cache=True)
    code, message, pid = xmlrpc.client.ServerProxy(api).getPid(rospy.get_name())
    if code != 1:
        raise RuntimeError('getPid of %s: %s' % (name, message))
    os.kill(pid, signal.SIGKILL)
    return pid


class OfflineReportTest(ReportHeaderTests, unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('offline_report_checker', anonymous=True)
        cls.report_path = rospy.get_param('~report')
        cls.map_path = rospy.get_param('~map')
        cls.robots = int(rospy.get_param('~robots'))
        cls.starts = parse_starts(rospy.get_param('~starts', ''))
        cls.algorithm = rospy.get_param('~algorithm', '')
        cls.expect_failed = sorted(parse_starts(rospy.get_param('~expect_failed', '')))
        cls.kill = int(rospy.get_param('~kill_robot', -1))
        cls.sim = rospy.get_param('~sim', 'kinematic')
        cls.min_side = int(rospy.get_param('~min_image_side', 64))
        cls.frame_period = float(rospy.get_param('~frame_period_s', 0.0))
        deadline = time.time() + float(rospy.get_param('~wait', 60.0))
        cls.killed_pid = None
        cls.kill_error = None
        if cls.kill >= 0:
            try:
                cls.killed_pid = kill_robot(cls.kill, float(rospy.get_param('~kill_after_travel', 1.5)), deadline)
            except Exception as e:  # reported by test_kill_happened
                cls.kill_error = str(e)
        cls.report = wait_for_report(cls.report_path, max(0.0, deadline - time.time()))
        cls.width, cls.height, cls.free = load_free_cells(cls.map_path)
        cls.min_visits = 1
        cls.ended_by = 'coverage'
        cls.header_extras = {'paths_from': 'pose'}

    def setUp(self):
        self.assertIsNotNone(self.report, 'no report was written to %s' % self.report_path)

    def failed_ids(self):
        return sorted(f['robot'] for f in self.report['failures'])

    def test_kill_happened(self):
        if self.kill < 0:
            self.skip('no ~kill_robot given: no robot is killed')
        self.assertIsNone(self.kill_error)
        self.assertIsNotNone(self.killed_pid)

    def test_images(self):
        if self.sim == 'bullet':
            assert_images_are_pictures(self, self.report, self.min_side)
        else:
            self.assertNotIn('images', self.report)

    def test_video_frames(self):
        if self.frame_period <= 0.0:
            self.skip('no ~frame_period_s given: no video frames are expected')
        folder = os.path.join(os.path.dirname(self.report['images'][0]), 'frames')
        frames = sorted(f for f in os.listdir(folder) if f.startswith('frame_') and f.endswith('.png'))
        # frames at sim time 0, p, 2p, ... while stepping; the clock may run a little past the report's end
        expected = int(self.report['sim']['sim_time_s'] / self.frame_period) + 1
        self.assertGreaterEqual(len(frames), expected - 1, frames)
        self.assertLessEqual(len(frames), expected + 1, frames)
        self.assertEqual(frames[0], 'frame_00000.png')
        width, height, distinct = png_size_and_distinct_bytes(os.path.join(folder, frames[-1]))
        self.assertGreaterEqual(min(width, height), self.min_side)
        self.assertGreater(distinct, 2)

    def test_complete(self):
        self.assertTrue(self.report['coverage']['complete'])

    def test_failures_are_the_expected_robots(self):
        self.assertEqual(self.failed_ids(), self.expect_failed)
        for f in self.report['failures']:
            self.assertGreater(f['time_s'], 0.0)
            self.assertTrue(f['reason'])
        if self.expect_failed:
            self.assertGreaterEqual(self.report['replans'], 1)

    def test_paths_are_walks_from_the_starts(self):
        assert_walks_from_starts(self, self.report, self.robots, self.starts, self.free, self.width)
        failed = self.failed_ids()
        for rb in self.report['robots']:
            path = rb['path']
            if rb['id'] == self.kill:
                self.assertGreaterEqual(len(path), 2, 'robot %d was killed after it moved' % rb['id'])
            if rb['id'] not in failed:
                self.assertEqual(path[-1], rb['start'], 'surviving robot %d is not back at its start' % rb['id'])

    def test_every_free_cell_covered(self):
        seen = set()
        for rb in self.report['robots']:
            seen.update(rb['path'])
        self.assertEqual(sorted(self.free - seen), [], 'free cells on no path')

    def test_metrics_match_paths(self):
        assert_metrics_match_paths(self, self.report)
        m = self.report['metrics']
        self.assertIn('closed-walk', m['lower_bound_kind'])
        if not self.expect_failed:
            # without failures the robots fly exactly the first plan, which the bound must not exceed
            self.assertEqual(self.report['replans'], 0)
            self.assertEqual(m['max_length'], self.report['plan']['max_length'])
            self.assertEqual(m['total_length'], self.report['plan']['total_length'])
            self.assertLessEqual(m['lower_bound'], m['max_length'])


if __name__ == '__main__':
    run_checker(PKG, 'offline_report', OfflineReportTest, sys.argv)
