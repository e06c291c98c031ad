#!/usr/bin/python3
"""No false failures at scale (issue 11 item 4): offline.launch runs of ROBOTS robots (default 50, sim:=kinematic,
maps/free_40x40.txt) while BUSY busy loops (`sh -c 'while :; do :; done'`, default 2) load the machine.

- RUNS clean runs (default 1): each must complete with "failures": [] (no live robot declared failed);
- with --kill, one more run in which robot KILL_ROBOT's quadOffline is SIGKILLed a few seconds after kernelNode's
  START: it must be the one failure reported ("failures" names exactly it), and the coverage must still complete
  (its cells replanned among the others).

After every run no process of it may remain (environment marker SWARM_COVERAGE_FAILURE_RUN). Prints one line per
run (wall time, sim time, failures, missed heartbeats). ctest does not run it yet (it does not pass reliably: see docs/benchmarks.md); the 5-run evidence of
docs/benchmarks.md is `test/ros/false_failures_test.py --runs 5` (about 2 min per run on a loaded 2-core machine).
Exit 0 when every run passed, 1 otherwise."""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import uuid

import psutil

from run_processes import command_line, free_port, marked_processes

MARKER = 'SWARM_COVERAGE_FAILURE_RUN'
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def members(key):
    """Live processes of the run whose marker is `key`."""
    return marked_processes(MARKER, key)


def kill_all(processes):
    for p in processes:
        try:
            p.kill()
        except psutil.Error:
            pass


def run_once(args, kill_robot):
    """One offline.launch run; returns (ok, summary line)."""
    key = uuid.uuid4().hex
    home = tempfile.mkdtemp(prefix='false_failures_')
    report = os.path.join(home, 'report.json')
    env = dict(os.environ)
    env.update({MARKER: key, 'ROS_HOME': home, 'ROS_LOG_DIR': os.path.join(home, 'log'),
                'ROS_MASTER_URI': 'http://localhost:%d' % free_port(), 'PATH': '/usr/bin:' + env['PATH']})
    command = ('source %s && exec roslaunch swarm_coverage offline.launch robots:=%d sim:=kinematic map:=%s '
               'report:=%s startup_timeout:=%d nodelets:=false' % (os.path.join(args.build, 'devel', 'setup.bash'),
                                                                   args.robots, args.map, report, args.startup_timeout))
    if kill_robot >= 0:
        # a slower clock (sim s per wall s), so that the robot is surely still on its tour when it is killed
        command += ' rate_factor:=4'
    log_path = os.path.join(home, 'roslaunch.log')
    begin = time.time()
    problems = []
    with open(log_path, 'w') as log:
        launch = subprocess.Popen(['bash', '-c', command], env=env, stdout=log, stderr=subprocess.STDOUT)
        killed = kill_robot < 0
        deadline = begin + args.run_timeout
        while launch.poll() is None and time.time() < deadline:
            time.sleep(0.2)
            if not killed:
                with open(log_path) as f:
                    started = 'kernelNode: START to' in f.read()
                if started:
                    time.sleep(args.kill_after)
                    name = '__name:=quad_%d_offline' % kill_robot
                    victims = [p for p in members(key) if name in command_line(p)]
                    kill_all(victims)
                    killed = True
                    if len(victims) != 1:
                        problems.append('found %d processes named quad_%d_offline' % (len(victims), kill_robot))
        if launch.poll() is None:
            problems.append('roslaunch still running after %.0f s' % args.run_timeout)
            launch.send_signal(signal.SIGINT)
            try:
                launch.wait(20)
            except subprocess.TimeoutExpired:
                pass
    wall = time.time() - begin
    time.sleep(3.0)
    left = members(key)
    if left:
        problems.append('%d processes of the run left after it ended' % len(left))
        kill_all(left)
    summary = {'wall_s': round(wall, 1), 'killed': kill_robot}
    if not os.path.exists(report):
        problems.append('no report')
    else:
        with open(report) as f:
            r = json.load(f)
        failed = sorted(x['robot'] for x in r.get('failures', []))
        summary.update({'complete': r['coverage']['complete'], 'ended_by': r.get('ended_by'),
                        'sim_time_s': r.get('sim', {}).get('sim_time_s'), 'failures': failed,
                        'reasons': [x.get('reason') for x in r.get('failures', [])],
                        'missed_heartbeats': r.get('missed_heartbeats'), 'replans': r.get('replans')})
        expected = [] if kill_robot < 0 else [kill_robot]
        if failed != expected:
            problems.append('failures %s, expected %s' % (failed, expected))
        if not r['coverage']['complete']:
            problems.append('coverage incomplete (ended_by %s)' % r.get('ended_by'))
    if problems:
        with open(log_path) as f:
            summary['log_tail'] = f.read()[-2500:]
    shutil.rmtree(home, ignore_errors=True)
    return not problems, json.dumps(summary) + ('' if not problems else '\nPROBLEMS: ' + '; '.join(problems))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--build', default=os.path.join(ROOT, 'build'), help='build folder (default: %(default)s)')
    parser.add_argument('--map', default=os.path.join(ROOT, 'maps', 'free_40x40.txt'))
    parser.add_argument('--robots', type=int, default=50)
    parser.add_argument('--runs', type=int, default=1, help='clean runs (0 false failures expected)')
    parser.add_argument('--kill', action='store_true', help='one more run with a robot killed')
    parser.add_argument('--kill-robot', type=int, default=7)
    parser.add_argument('--kill-after', type=float, default=0.0, help='wall seconds after START is logged')
    parser.add_argument('--busy', type=int, default=2, help='busy loops loading the machine')
    parser.add_argument('--run-timeout', type=float, default=400.0, help='wall seconds per run')
    parser.add_argument('--startup-timeout', type=int, default=300, help="kernelNode's ~startup_timeout")
    args = parser.parse_args()
    args.build = os.path.abspath(args.build)
    busy_key = uuid.uuid4().hex
    busy_env = dict(os.environ)
    busy_env[MARKER] = busy_key
    busy = [subprocess.Popen(['sh', '-c', 'while :; do :; done'], env=busy_env) for _ in range(args.busy)]
    ok_all = True
    try:
        plan = [-1] * args.runs + ([args.kill_robot] if args.kill else [])
        for k, victim in enumerate(plan):
            ok, line = run_once(args, victim)
            ok_all = ok_all and ok
            print('run %d/%d (%s): %s %s' % (k + 1, len(plan), 'kill robot %d' % victim if victim >= 0 else 'clean',
                                             'ok' if ok else 'FAILED', line))
            sys.stdout.flush()
    finally:
        for b in busy:
            b.kill()
        kill_all(members(busy_key))
    print('false_failures_test: %s (%d robots, %d busy loops)' % ('passed' if ok_all else 'FAILED', args.robots,
                                                                   args.busy))
    return 0 if ok_all else 1


if __name__ == '__main__':
    sys.exit(main())
