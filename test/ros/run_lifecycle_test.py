#!/usr/bin/python3
"""Nothing of a run is left running (issue 11 item 3), for real roslaunch runs of online.launch (sim:=kinematic):

- interrupted: a 20-robot run gets SIGINT while roslaunch is still spawning its nodes, then its master is SIGKILLed;
- master killed: the master of a running 20-robot run is SIGKILLed (roslaunch itself is left alone);
- run ended: a 4-robot run launched with required:=false ends by itself (the monitor's report): the monitor's
  ENDED on run_state must end every other node although roslaunch would not.

In each case no process of the run (found by an environment marker, SWARM_COVERAGE_LIFECYCLE_RUN, since roslaunch
setsid's every node) may remain after a few seconds. Run by ctest; `--build DIR` (the build folder, for
devel/setup.bash). Exit 0 when all pass."""
import argparse
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest
import uuid

import psutil

from run_processes import command_line, free_port, marked_processes

MARKER = 'SWARM_COVERAGE_LIFECYCLE_RUN'
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.path.join(ROOT, 'build')
FREE_MAP = os.path.join(ROOT, 'maps', 'free_40x40.txt')
SMALL_MAP = os.path.join(ROOT, 'maps', 'omega2_6x6.txt')
#: wall seconds every process of a run gets to exit once the run is over ("within a few seconds")
EXIT_GRACE_S = 10.0
#: wall seconds roslaunch and rosout get after a SIGINT with the master dead (roslaunch's SIGINT-to-SIGTERM is 15 s)
ROSLAUNCH_GRACE_S = 30.0


def run_members(key):
    """Live processes of the run whose marker is `key`."""
    return marked_processes(MARKER, key)


def describe(processes):
    return '\n'.join('%d %s' % (p.pid, command_line(p)[:160]) for p in processes)


def is_node(process):
    return 'devel/lib/swarm_coverage' in command_line(process)


def is_master(process):
    return 'rosmaster' in command_line(process)


class LaunchedRun:
    """roslaunch swarm_coverage online.launch ARGS under its own master port, ROS_HOME and marker."""

    def __init__(self, args):
        self.key = uuid.uuid4().hex
        self.home = tempfile.mkdtemp(prefix='lifecycle_')
        self.report = os.path.join(self.home, 'report.json')
        env = dict(os.environ)
        env.update({MARKER: self.key, 'ROS_HOME': self.home, 'ROS_LOG_DIR': os.path.join(self.home, 'log'),
                    'ROS_MASTER_URI': 'http://localhost:%d' % free_port(), 'PATH': '/usr/bin:' + env['PATH']})
        setup = os.path.join(BUILD, 'devel', 'setup.bash')
        command = 'source %s && exec roslaunch swarm_coverage online.launch %s report:=%s' % (
            setup, ' '.join(args), self.report)
        self.log = open(os.path.join(self.home, 'roslaunch.log'), 'w')
        self.launch = subprocess.Popen(['bash', '-c', command], env=env, stdout=self.log, stderr=subprocess.STDOUT)

    def members(self):
        return run_members(self.key)

    def wait_nodes(self, count, timeout_s):
        """Waits until at least `count` node processes of the run exist; returns how many there are."""
        deadline = time.time() + timeout_s
        n = 0
        while time.time() < deadline:
            n = sum(1 for p in self.members() if is_node(p))
            if n >= count:
                return n
            time.sleep(0.05)
        return n

    def kill_master(self):
        masters = [p for p in self.members() if is_master(p)]
        for p in masters:
            p.send_signal(signal.SIGKILL)
        return len(masters)

    def wait_gone(self, timeout_s, keep=lambda p: True):
        """Waits until no process of the run for which keep(p) holds remains; returns the remaining ones."""
        deadline = time.time() + timeout_s
        while True:
            left = [p for p in self.members() if keep(p)]
            if not left or time.time() > deadline:
                return left
            time.sleep(0.2)

    def cleanup(self):
        for p in self.members():
            try:
                p.kill()
            except psutil.Error:
                pass
        try:
            self.launch.wait(10)
        except subprocess.TimeoutExpired:
            pass
        self.log.close()
        shutil.rmtree(self.home, ignore_errors=True)

    def log_text(self):
        self.log.flush()
        with open(os.path.join(self.home, 'roslaunch.log')) as f:
            return f.read()[-3000:]


class RunLifecycleTest(unittest.TestCase):
    # The one-process-per-node layout (nodelets:=false) has the most processes to end; the nodelet layout (the
    # default) is checked by the last two tests.
    def check_interrupted_during_startup_then_master_killed(self, layout, processes):
        run = LaunchedRun(['robots:=20', 'sim:=kinematic', 'map:=' + FREE_MAP, layout])
        try:
            spawned = run.wait_nodes(processes, 120.0)
            self.assertGreaterEqual(spawned, processes, run.log_text())
            run.launch.send_signal(signal.SIGINT)  # roslaunch is still spawning nodes or loading nodelets
            time.sleep(0.5)
            run.kill_master()
            left = run.wait_gone(EXIT_GRACE_S, keep=is_node)
            self.assertEqual(left, [], 'nodes still running %.0f s after SIGINT + SIGKILL of the master:\n%s\n%s' %
                             (EXIT_GRACE_S, describe(left), run.log_text()))
            # roslaunch itself and its rosout (not ours) follow: roslaunch escalates SIGINT to SIGTERM after 15 s
            left = run.wait_gone(ROSLAUNCH_GRACE_S)
            self.assertEqual(left, [], 'still running %.0f s after SIGINT + SIGKILL of the master:\n%s\n%s' %
                             (ROSLAUNCH_GRACE_S, describe(left), run.log_text()))
        finally:
            run.cleanup()

    def test_interrupted_during_startup_then_master_killed(self):
        self.check_interrupted_during_startup_then_master_killed('nodelets:=false', 8)  # of 42 node processes

    def check_master_killed_while_running(self, layout, processes):
        run = LaunchedRun(['robots:=20', 'sim:=kinematic', 'map:=' + FREE_MAP, 'timeout:=100000', layout])
        try:
            spawned = run.wait_nodes(processes, 180.0)
            self.assertEqual(spawned, processes, run.log_text())
            time.sleep(3.0)
            self.assertEqual(run.kill_master(), 1)
            left = run.wait_gone(EXIT_GRACE_S, keep=is_node)
            self.assertEqual(left, [], 'nodes still running %.0f s after SIGKILL of the master:\n%s' %
                             (EXIT_GRACE_S, describe(left)))
        finally:
            run.cleanup()

    def test_master_killed_while_running(self):
        self.check_master_killed_while_running('nodelets:=false', 42)  # 20 quads, 20 vehicles, sim_clock, monitor

    def test_every_node_exits_on_the_monitors_end_of_run(self):
        # required:=false: roslaunch does not end the run when the monitor exits; ENDED on run_state must.
        run = LaunchedRun(['robots:=4', 'sim:=kinematic', 'map:=' + SMALL_MAP, 'required:=false',
                           'rate_factor:=10', 'nodelets:=false'])
        try:
            deadline = time.time() + 180.0
            while not os.path.exists(run.report) and time.time() < deadline:
                time.sleep(0.2)
            self.assertTrue(os.path.exists(run.report), 'no report:\n' + run.log_text())
            left = run.wait_gone(EXIT_GRACE_S, keep=is_node)
            self.assertEqual(left, [], 'nodes still running %.0f s after the report:\n%s' %
                             (EXIT_GRACE_S, describe(left)))
            self.assertIsNone(run.launch.poll(), 'roslaunch ended by itself: the test would prove nothing')
        finally:
            run.launch.send_signal(signal.SIGINT)
            run.cleanup()

    def test_nodelet_layout_ends_when_its_master_is_killed(self):
        self.check_master_killed_while_running('nodelets:=true', 1)  # swarm_manager hosts every node of the run

    def test_nodelet_layout_interrupted_during_startup_then_master_killed(self):
        self.check_interrupted_during_startup_then_master_killed('nodelets:=true', 1)  # the manager is loading


if __name__ == '__main__':
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--build', default=BUILD, help='build folder (default: %(default)s)')
    args, rest = parser.parse_known_args()
    BUILD = os.path.abspath(args.build)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
