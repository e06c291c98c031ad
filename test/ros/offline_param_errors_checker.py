#!/usr/bin/python3
"""rostest checker: kernelNode and quadOffline given malformed parameters exit cleanly (code 2, no crash, nothing
written) with a clear ROS_FATAL message; and the thesis's positional arguments (Table 7.1: kernelNode MAP ROBOTS,
quadOffline ROBOT_ID Z CONTROL_MODE) start the nodes."""
import os
import signal
import subprocess
import sys
import tempfile
import unittest

import rospkg
import rostest

from param_checks import PKG, assert_bad_parameter_exit, executable, fresh_node_name, run_node


class OfflineParameterErrorTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.map = os.path.join(rospkg.RosPack().get_path(PKG), 'maps', 'omega2_6x6.txt')  # vertex 3 is blocked
        cls.tmp = tempfile.mkdtemp(prefix='offline_param_errors_')
        cls.report = os.path.join(cls.tmp, 'report.json')

    def expect_error(self, node, args, *fragments):
        proc = run_node(node, args, 'bad_offline')
        assert_bad_parameter_exit(self, proc.returncode, proc.stderr, fragments)
        self.assertFalse(os.path.exists(self.report), 'a report was written')

    def kernel_error(self, args, *fragments):
        self.expect_error('kernelNode', args, *fragments)

    def test_kernel_missing_report(self):
        self.kernel_error(['_map:=' + self.map, '_robots:=3'], 'missing required parameter ~report')

    def test_kernel_missing_map_and_robots(self):
        self.kernel_error(['_robots:=3', '_report:=' + self.report], 'missing required parameter ~map')
        self.kernel_error(['_map:=' + self.map, '_report:=' + self.report], 'missing required parameter ~robots')

    def test_kernel_bad_map_names_file_and_line(self):
        with tempfile.NamedTemporaryFile('w', suffix='.txt', dir=self.tmp, delete=False) as f:
            f.write('0 0\n0 7\n')
            path = f.name
        self.kernel_error(['_map:=' + path, '_robots:=2', '_report:=' + self.report], path + ':2:')
        self.kernel_error(['_map:=/nonexistent/none.txt', '_robots:=2', '_report:=' + self.report],
                          '/nonexistent/none.txt')

    def test_kernel_bad_values(self):
        base = ['_map:=' + self.map, '_report:=' + self.report]
        self.kernel_error(base + ['_robots:=0'], 'at least 1')
        self.kernel_error(base + ['_robots:=2', '_algorithm:=bogus'], "unknown planner 'bogus'", 'greedy-fw')
        self.kernel_error(base + ['_robots:=2', '_starts:=3'], 'obstacle')
        self.kernel_error(base + ['_robots:=2', '_starts:=0,1,2'], '3 starts for 2 robots')
        self.kernel_error(base + ['_robots:=2', '_timeout:=-1'], '~timeout')
        self.kernel_error(base + ['_robots:=two'], '~robots')
        self.kernel_error(base + ['_robots:=2', '_allow_unreachable:=maybe'], '~allow_unreachable')

    def test_kernel_positional_arguments_are_checked(self):
        self.kernel_error(['/nonexistent/positional.txt', '2', '_report:=' + self.report], '/nonexistent/positional.txt')
        self.kernel_error([self.map, 'three', '_report:=' + self.report], "'three' is not an integer")
        self.kernel_error([self.map, '2', 'extra', '_report:=' + self.report], 'too many positional arguments')

    def test_quad_offline_bad_parameters(self):
        self.expect_error('quadOffline', ['_map:=' + self.map], 'missing required parameter ~robot_id')
        self.expect_error('quadOffline', ['_robot_id:=0'], 'missing required parameter ~map')
        self.expect_error('quadOffline', ['_robot_id:=-1', '_map:=' + self.map], 'robot id must be non-negative')
        self.expect_error('quadOffline', ['0', 'high', '_map:=' + self.map], 'flight height')
        self.expect_error('quadOffline', ['0', '1.0', 'bullet', '_map:=' + self.map], "control mode 'bullet'")
        self.expect_error('quadOffline', ['_robot_id:=0', '_map:=' + self.map, '_reach_threshold:=0'], 'threshold')

    def run_until_interrupted(self, args, seconds=3.0):
        proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        try:
            out, err = proc.communicate(timeout=seconds)
            self.fail('the node exited with %d: %s %s' % (proc.returncode, out, err))
        except subprocess.TimeoutExpired:
            pass
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=20)
        self.assertEqual(proc.returncode, 0, err)
        return out

    def test_positional_arguments_start_the_nodes(self):
        out = self.run_until_interrupted([executable('kernelNode'), self.map, '2', '_report:=' + self.report,
                                          '_algorithm:=greedy-fw', fresh_node_name('positional_kernel')])
        self.assertIn('greedy-fw planned 2 robots on ' + self.map, out)
        self.assertIn('waiting for the robots: 0 of 2 ready', out)
        self.assertFalse(os.path.exists(self.report), 'no robot ever completed, yet a report was written')
        out = self.run_until_interrupted([executable('quadOffline'), '1', '2.5', 'field', '_map:=' + self.map,
                                          fresh_node_name('positional_quad')], seconds=2.0)
        self.assertIn('quadOffline 1 on ' + self.map + ': z 2.50 m, field mode', out)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'offline_param_errors', OfflineParameterErrorTest, sys.argv)
