#!/usr/bin/python3
"""rostest checker of the launch files' argument checks (launch/include/check_args.launch) and defaults.

A bad robots, sim or algorithm value must end `roslaunch` within seconds with exit code 1 and a message naming
the arg and the allowed values, before any node starts; valid values list the expected nodes; images_dir drops
the extension of the report's file name only; report defaults to $ROS_HOME/..._report.json, /tmp without
ROS_HOME (launch/README.md)."""
import os
import re
import signal
import subprocess
import sys
import tempfile
import unittest

import roslib.packages
import rospkg
import rostest
import yaml

PKG = 'swarm_coverage'
HANG_GUARD_S = 60  # a launch that has not ended by then is killed and the test fails


def run(command, env=None):
    """Runs command in its own process group; returns (exit code, stdout + stderr); kills it when it hangs."""
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                            env=env, start_new_session=True)
    try:
        out, _ = proc.communicate(timeout=HANG_GUARD_S)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            out, _ = proc.communicate(timeout=15)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            out, _ = proc.communicate()
        return None, out
    return proc.returncode, out


class LaunchArgsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix='launch_args_')
        cls.map = os.path.join(rospkg.RosPack().get_path(PKG), 'maps', 'omega2_6x6.txt')

    def launch_fails(self, launch, arg, *fragments):
        """A real `roslaunch` with one bad arg: exit 1, every fragment in its output, no process started."""
        report = os.path.join(self.tmp, '%s_%s.json' % (launch, re.sub(r'\W', '_', arg)))
        code, out = run(['roslaunch', PKG, launch + '.launch', arg, 'report:=' + report, 'output:=screen'])
        self.assertIsNotNone(code, '%s.launch %s did not end within %d s: %s' % (launch, arg, HANG_GUARD_S, out))
        self.assertEqual(code, 1, '%s.launch %s: exit %d: %s' % (launch, arg, code, out))
        self.assertIn('%s.launch: bad arg %s' % (launch, arg), out)
        for fragment in fragments:
            self.assertIn(fragment, out)
        self.assertNotIn('process[', out, 'a node was started')
        self.assertFalse(os.path.exists(report), 'a report was written')
        return out

    def test_online_zero_robots(self):
        self.launch_fails('online', 'robots:=0', 'an integer, at least 1')

    def test_offline_zero_robots(self):
        self.launch_fails('offline', 'robots:=0', 'an integer, at least 1')

    def test_robots_not_a_number(self):
        self.launch_fails('online', 'robots:=three', 'an integer, at least 1')
        self.launch_fails('offline', 'robots:=1.5', 'an integer, at least 1')

    def test_online_misspelt_sim(self):
        self.launch_fails('online', 'sim:=Kinematic', 'one of: bullet, kinematic')

    def test_offline_misspelt_sim(self):
        self.launch_fails('offline', 'sim:=Kinematic', 'one of: bullet, kinematic')

    def test_online_unknown_algorithm(self):
        self.launch_fails('online', 'algorithm:=foo', 'one of: nc, lrta, ec, pg')
        self.launch_fails('online', 'algorithm:=NC', 'one of: nc, lrta, ec, pg')

    def test_offline_unknown_algorithm_lists_kernel_nodes_planners(self):
        out = self.launch_fails('offline', 'algorithm:=foo', '(empty: the default)')
        allowed = re.search(r'bad arg algorithm:=foo \(one of: \(empty: the default\), ([^)]*)\)', out)
        self.assertIsNotNone(allowed, out)
        # the launch file's list is kernelNode's own (its ~algorithm error lists every planner it knows)
        kernel = roslib.packages.find_node(PKG, 'kernelNode')[0]
        code, err = run([kernel, '_map:=' + self.map, '_robots:=1', '_report:=' + os.path.join(self.tmp, 'k.json'),
                         '_algorithm:=foo', '__name:=launch_args_kernel'])
        self.assertEqual(code, 2, err)
        planners = re.search(r"unknown planner 'foo' \(one of ([^)]*)\)", err)
        self.assertIsNotNone(planners, err)
        self.assertEqual(sorted(allowed.group(1).split(', ')), sorted(planners.group(1).split(', ')))

    def nodes(self, launch, *args):
        code, out = run(['roslaunch', '--nodes', PKG, launch + '.launch'] + list(args))
        self.assertEqual(code, 0, out)
        return set(out.split())

    def test_valid_values_list_the_nodes(self):
        self.assertEqual(self.nodes('online', 'robots:=2', 'sim:=kinematic', 'algorithm:=pg', 'nodelets:=false'),
                         {'/sim_clock', '/coverage_monitor', '/quad_0_coverage', '/quad_1_coverage',
                          '/quad_0_vehicle', '/quad_1_vehicle'})
        self.assertEqual(self.nodes('offline', 'robots:=1', 'algorithm:=partition', 'nodelets:=false'),
                         {'/bullet_sim', '/kernelNode', '/quad_0_offline'})
        self.assertEqual(self.nodes('offline', 'robots:=1', 'algorithm:=', 'sim:=bullet', 'nodelets:=false'),
                         {'/bullet_sim', '/kernelNode', '/quad_0_offline'})

    def test_nodelet_layout_is_one_node(self):
        # the default (issue 11): every node a nodelet of swarm_manager, whatever the number of robots
        self.assertEqual(self.nodes('online', 'robots:=40', 'sim:=kinematic'), {'/swarm_manager'})
        self.assertEqual(self.nodes('offline', 'robots:=40', 'sim:=bullet'), {'/swarm_manager'})
        self.assertEqual(self.params('online', 'robots:=3', 'sim:=kinematic')['/swarm_manager/nodelets'],
                         'kinematic_vehicles=swarm_coverage/KinematicVehicles online_quads=swarm_coverage/OnlineQuads '
                         'coverage_monitor=swarm_coverage/CoverageMonitor sim_clock=swarm_coverage/SimClock')

    def params(self, launch, *args, env=None):
        code, out = run(['roslaunch', '--dump-params', PKG, launch + '.launch'] + list(args), env=env)
        self.assertEqual(code, 0, out)
        return yaml.safe_load(out)

    def test_images_dir_drops_the_extension_of_the_file_name_only(self):
        for launch in ('online', 'offline'):
            for report, images in (('/tmp/review/my.dir/report', '/tmp/review/my.dir/report_images'),
                                   ('/tmp/run.v2/run.json', '/tmp/run.v2/run_images'),
                                   ('/tmp/a.b.json', '/tmp/a.b_images')):
                self.assertEqual(self.params(launch, 'report:=' + report)['/bullet_sim/images_dir'], images,
                                 '%s.launch report:=%s' % (launch, report))

    def test_report_defaults_to_ros_home_else_tmp(self):
        env = dict(os.environ)
        env['ROS_HOME'] = self.tmp
        self.assertEqual(self.params('online', env=env)['/coverage_monitor/report'],
                         os.path.join(self.tmp, 'online_report.json'))
        self.assertEqual(self.params('offline', env=env)['/kernelNode/report'],
                         os.path.join(self.tmp, 'offline_report.json'))
        del env['ROS_HOME']
        env['ROS_LOG_DIR'] = os.path.join(self.tmp, 'log')  # roslaunch's own log, not ~/.ros
        self.assertEqual(self.params('online', env=env)['/coverage_monitor/report'], '/tmp/online_report.json')
        self.assertEqual(self.params('offline', env=env)['/kernelNode/report'], '/tmp/offline_report.json')


if __name__ == '__main__':
    rostest.rosrun(PKG, 'launch_args', LaunchArgsTest, sys.argv)
