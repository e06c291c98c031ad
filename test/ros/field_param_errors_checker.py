#!/usr/bin/python3
"""rostest checker: field_bridge given malformed parameters or fleet files, and field_emulator given bad
arguments, exit 2 with a message naming the parameter, and write no report (issue 12)."""
import os
import shutil
import sys
import tempfile
import unittest

import rospkg
import rostest

from param_checks import PKG, assert_bad_parameter_exit, run_node


class FieldParameterErrorTest(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        cls.map = os.path.join(rospkg.RosPack().get_path(PKG), 'maps', 'omega2_6x6.txt')  # vertex 3 is blocked
        cls.tmp = tempfile.mkdtemp(prefix='field_param_errors_')
        cls.report = os.path.join(cls.tmp, 'report.json')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def fleet(self, text):
        path = os.path.join(self.tmp, 'fleet.yaml')
        with open(path, 'w') as f:
            f.write(text)
        return path

    def bridge_error(self, args, *fragments):
        proc = run_node('field_bridge', args + ['_report:=' + self.report,
                                                '_coverage_report:=' + self.report + '.coverage.json'],
                        'bad_field_bridge')
        assert_bad_parameter_exit(self, proc.returncode, proc.stderr, ('field_bridge: parameter',) + fragments)
        self.assertFalse(os.path.exists(self.report), 'a report was written')

    def test_missing_required(self):
        self.bridge_error(['_robots:=2'], '~map', 'is required')
        self.bridge_error(['_map:=' + self.map], '~robots', 'is required')

    def test_bad_map_and_starts(self):
        self.bridge_error(['_map:=/nonexistent/none.txt', '_robots:=1'], '~map', '/nonexistent/none.txt')
        self.bridge_error(['_map:=' + self.map, '_robots:=2', '_starts:=3'], '~starts', 'obstacle')
        self.bridge_error(['_map:=' + self.map, '_robots:=two'], '~robots', 'an integer')

    def test_bad_timing(self):
        base = ['_map:=' + self.map, '_robots:=1']
        self.bridge_error(base + ['_setpoint_rate:=5.0'], '~setpoint_rate', '[10.0, 100.0]')
        self.bridge_error(base + ['_link_timeout:=0.0'], '~link_timeout')
        self.bridge_error(base + ['_udp_base_port:=80'], '~udp_base_port')
        self.bridge_error(base + ['_bounds_margin:=-1.0'], '~bounds_margin')
        self.bridge_error(base + ['_abort_on_failure:=maybe'], '~abort_on_failure', 'true or false')
        self.bridge_error(base + ['_own_sysid:=0'], '~own_sysid')

    def test_bad_fleet_files(self):
        base = ['_map:=' + self.map, '_robots:=1']
        self.bridge_error(base + ['_fleet:=/nonexistent/fleet.yaml'], '~fleet', 'cannot read')
        path = self.fleet('vehicles:\n  - {url: "udpin:127.0.0.1:14540", sysid: 300, autopilot: px4}\n')
        self.bridge_error(base + ['_fleet:=' + path], 'vehicle 0.sysid', '[1, 254]')
        path = self.fleet('vehicles:\n  - {url: "udpin:127.0.0.1:14540", sysid: 1, autopilot: betaflight}\n')
        self.bridge_error(base + ['_fleet:=' + path], 'vehicle 0.autopilot')

    def test_report_needs_the_coverage_report(self):
        proc = run_node('field_bridge', ['_map:=' + self.map, '_robots:=1', '_report:=' + self.report],
                        'bad_field_bridge')
        assert_bad_parameter_exit(self, proc.returncode, proc.stderr, ['~coverage_report'])

    def test_emulator_arguments(self):
        for args, fragment in [(['--url', 'udpout:127.0.0.1:14999', '--sysid', '0'], '--sysid'),
                               (['--url', 'udpout:10.0.0.1:14999', '--sysid', '1'], 'loopback'),
                               (['--url', 'udpout:127.0.0.1:14999', '--sysid', '1', '--loss', '1.5'], '--loss'),
                               (['--url', 'udpout:127.0.0.1:14999', '--sysid', '1', '--home', '1,2'], '--home'),
                               (['--sysid', '1'], '--url')]:
            proc = run_node('field_emulator', args, 'bad_field_emulator')
            assert_bad_parameter_exit(self, proc.returncode, proc.stderr, [fragment], fatal=False)


if __name__ == '__main__':
    rostest.rosrun(PKG, 'field_param_errors', FieldParameterErrorTest, sys.argv)
