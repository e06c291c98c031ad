#!/usr/bin/python3
"""rostest checker: bullet_sim given malformed parameters exits with code 2 (no crash, before it publishes) and a
ROS_FATAL message naming what is wrong: missing ~map, bad ~robots, a start on a building, vehicles that would
overlap, an unreadable or wrong gains file, bad rates."""
import os
import sys
import tempfile
import unittest

import rospkg
import rostest

from param_checks import PKG, assert_bad_parameter_exit, run_node


class BulletParameterTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        maps = os.path.join(rospkg.RosPack().get_path(PKG), 'maps')
        cls.free_map = os.path.join(maps, 'omega0_6x6.txt')
        cls.obstacle_map = os.path.join(maps, 'omega2_6x6.txt')  # vertex 3 (row 0, col 3) is blocked

    def expect_bad(self, words, **params):
        proc = run_node('bullet_sim', ['_%s:=%s' % (k, v) for k, v in params.items()], 'bad_bullet')
        assert_bad_parameter_exit(self, proc.returncode, proc.stdout + proc.stderr, words, fatal=False)

    def test_missing_map(self):
        self.expect_bad(['~map'], robots=1)

    def test_unreadable_map(self):
        self.expect_bad(['~map', 'no_such_map.txt'], map='/nonexistent/no_such_map.txt', robots=1)

    def test_no_robots(self):
        self.expect_bad(['~robots'], map=self.free_map, robots=0)

    def test_start_on_a_building(self):
        self.expect_bad(['3'], map=self.obstacle_map, robots=1, starts='3')

    def test_vehicles_would_overlap(self):
        self.expect_bad(['cannot place the vehicles'], map=self.free_map, robots=2, starts='0', z_step=0.0)

    def test_bad_gains_file(self):
        with tempfile.NamedTemporaryFile('w', suffix='.yaml', delete=False) as f:
            f.write('position_kp_xyz: 4.0\n')
        try:
            self.expect_bad(['~gains'], map=self.free_map, robots=1, gains=f.name)
        finally:
            os.remove(f.name)

    def test_bad_rates(self):
        self.expect_bad(['~physics_hz'], map=self.free_map, robots=1, physics_hz=0)
        self.expect_bad(['~pose_rate'], map=self.free_map, robots=1, pose_rate=2000)
        self.expect_bad(['~rate_factor'], map=self.free_map, robots=1, rate_factor=-1)

    def test_frames_need_a_folder(self):
        self.expect_bad(['~images_dir'], map=self.free_map, robots=1, frame_period_s=1.0)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'bullet_param_errors', BulletParameterTest, sys.argv)
