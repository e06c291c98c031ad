#!/usr/bin/python3
"""rostest checker: node executables given malformed parameters exit cleanly (code 2, no crash) with a clear
message on stderr; and the thesis's positional arguments (Table 7.1) start a quad node that runs."""
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rospkg
import rostest

from param_checks import PKG, assert_bad_parameter_exit, executable, fresh_node_name, run_node


class ParameterErrorTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.maps = os.path.join(rospkg.RosPack().get_path(PKG), 'maps')
        cls.obstacle_map = os.path.join(cls.maps, 'omega2_6x6.txt')  # vertex 3 (row 0, col 3) is blocked

    def expect_error(self, node, args, *fragments):
        proc = run_node(node, args, 'bad_params')
        assert_bad_parameter_exit(self, proc.returncode, proc.stderr, fragments)

    def test_missing_map_file(self):
        self.expect_error('quadNodeCount', ['_robot_id:=0', '_robots:=3', '_map:=/nonexistent/none.txt'],
                          '/nonexistent/none.txt')

    def test_malformed_map_names_file_and_line(self):
        with tempfile.NamedTemporaryFile('w', suffix='.txt', delete=False) as f:
            f.write('0 0\n0 7\n')
            path = f.name
        try:
            self.expect_error('quadLRTA', ['_robot_id:=0', '_robots:=1', '_map:=' + path], path + ':2:')
        finally:
            os.unlink(path)

    def test_robot_id_out_of_range(self):
        self.expect_error('quadNodeCount', ['_robot_id:=5', '_robots:=3', '_map:=' + self.obstacle_map],
                          'robot id 5 is out of range 0..2')

    def test_start_on_obstacle(self):
        self.expect_error('quadEdgeCount', ['_robot_id:=0', '_robots:=1', '_map:=' + self.obstacle_map, '_start:=3'],
                          'obstacle')

    def test_start_outside_map(self):
        self.expect_error('quadPatrolGRAPH', ['_robot_id:=1', '_robots:=2', '_map:=' + self.obstacle_map,
                                              '_starts:=0,99'], '99', 'outside')

    def test_drop_probability_outside_0_1(self):
        self.expect_error('quadNodeCount', ['_robot_id:=0', '_robots:=1', '_map:=' + self.obstacle_map,
                                            '_drop_probability:=1.5'], '~drop_probability', '[0, 1]')

    def test_missing_robot_count(self):
        self.expect_error('quadNodeCount', ['_robot_id:=0', '_map:=' + self.obstacle_map],
                          'missing required parameter ~robots')

    def test_positional_arguments_are_checked(self):
        self.expect_error('quadNodeCount', ['0', '/nonexistent/positional.txt', '1.0', 'sim', '0', '1', '_robots:=1'],
                          '/nonexistent/positional.txt')
        self.expect_error('quadNodeCount', ['0', self.obstacle_map, '1.0', 'bullet', '0', '1', '_robots:=1'],
                          "control mode 'bullet'")
        self.expect_error('quadNodeCount', ['0', self.obstacle_map, 'high', '_robots:=1'], 'flight height')

    def test_monitor_without_report(self):
        self.expect_error('coverage_monitor', ['_robots:=1', '_map:=' + self.obstacle_map], '~report')

    def test_vehicle_bad_speed(self):
        self.expect_error('kinematic_vehicle', ['_robot_id:=0', '_map:=' + self.obstacle_map, '_speed:=-1'], '~speed')

    def test_positional_arguments_start_a_node(self):
        args = [executable('quadNodeCount'), '0', self.obstacle_map, '1.0', 'sim', '0', '1', '_robots:=1',
                '_wait_for_monitor:=false', fresh_node_name('positional')]
        proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        time.sleep(2.0)
        if proc.poll() is not None:
            self.fail('the node exited with %d: %s' % (proc.returncode, proc.stderr.read()))
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=20)
        self.assertEqual(proc.returncode, 0, err)
        self.assertIn('robot 0/1 (nc)', out)
        self.assertIn('start 0', out)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'param_errors', ParameterErrorTest, sys.argv)
