#!/usr/bin/python3
"""No false failures at scale (issue 11 item 4): offline.launch runs of ROBOTS robots (default 50, sim:=kinematic,
maps/free_40x40.txt) while BUSY busy loops (`sh -c 'while :; do :; done'`, default 2) load the machine.

- RUNS clean runs (default 1): each must complete with "failures": [] (no live robot declared failed);
- with --kill, one more run in which robot KILL_ROBOT (default: the one with the longest first plan, which surely
  still has work) dies as soon as kernelNode's START line is in roslaunch's
  log (its quadOffline SIGKILLed; with --nodelets the host's `~kill_robot` fault, launch/README.md): it must be the
  one failure reported ("failures" names exactly it), and the coverage must still complete (its cells replanned);
- with --stall (process layout), one more run in which robot KILL_ROBOT's quadOffline is stopped (SIGSTOP) for
  STALL_S wall seconds at START and then continued: the other robots, which wait for the held clock meanwhile, are
  alive, so no other robot may be failed, nor dropped by sim_clock's leash (its "no longer waits" warnings).

The nodes log line-buffered (ROSCONSOLE_STDOUT_LINE_BUFFERED), so the START line is seen when it is written.
After every run no process of it may remain (environment marker SWARM_COVERAGE_FAILURE_RUN). Prints one line per
run (wall time, sim time, failures, sim_clock's drops, missed heartbeats). ctest runs `--kill --nodelets`
(CMakeLists.txt); the process layout (no --nodelets) is by hand: it still has false failures (docs/benchmarks.md).
Exit 0 when every run passed, 1 otherwise."""
import argparse
import json
import os
import re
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


def clock_drops(log_path):
    """The robots sim_clock stopped waiting for (its "no longer waits" warnings, which reach roslaunch's log)."""
    with open(log_path, errors='replace') as f:
        return [int(m.group(1)) for m in re.finditer(r'sim_clock: robot (\d+) has sent no heartbeat', f.read())]


def first_plans(home, log_path):
    """{robot: vertices of its first plan} from the quads' "START plan 1, K vertices" lines (the nodelet layout's in
    roslaunch's log, the process layout's in each quadOffline's own stdout log)."""
    files = [log_path]
    for folder, _, names in os.walk(os.path.join(home, 'log')):
        files += [os.path.join(folder, n) for n in names if n.startswith('quad_') and n.endswith('stdout.log')]
    plans = {}
    for path in files:
        with open(path, errors='replace') as f:
            for m in re.finditer(r'quadOffline (\d+): START plan 1, (\d+) vertices', f.read()):
                plans[int(m.group(1))] = int(m.group(2))
    return plans


def choose_victim(args, home, log_path):
    """--kill-robot, or (-1) the robot with the longest first plan once every robot has logged it (at most 20 s
    wall): the victim must still have work when it dies, or it is rightly not failed (a robot done is not judged;
    the planner gives some of 50 robots only a few cells)."""
    if args.kill_robot >= 0:
        return args.kill_robot
    deadline = time.time() + 20.0
    plans = first_plans(home, log_path)
    while len(plans) < args.robots and time.time() < deadline:
        time.sleep(0.2)
        plans = first_plans(home, log_path)
    return max(sorted(plans), key=lambda robot: plans[robot]) if plans else 0


def run_once(args, kind):
    """One offline.launch run of `kind` (clean, kill or stall); returns (ok, summary line). kill: the victim
    (choose_victim) dies at START and must be the one failure. stall: the victim's process is stopped (SIGSTOP) for
    --stall-s wall seconds at START and then continued; no other robot may be failed or dropped by sim_clock (the
    robots waiting for the held clock meanwhile are alive)."""
    key = uuid.uuid4().hex
    home = tempfile.mkdtemp(prefix='false_failures_')
    report = os.path.join(home, 'report.json')
    env = dict(os.environ)
    # line-buffered rosconsole: kernelNode's START line reaches roslaunch's log at once, not when the node exits
    # and flushes its block-buffered stdout (which is why the kill came after the run had ended, before)
    env.update({MARKER: key, 'ROS_HOME': home, 'ROS_LOG_DIR': os.path.join(home, 'log'),
                'ROSCONSOLE_STDOUT_LINE_BUFFERED': '1',
                'ROS_MASTER_URI': 'http://localhost:%d' % free_port(), 'PATH': '/usr/bin:' + env['PATH']})
    setup = os.path.join(args.build, 'devel', 'setup.bash')
    command = ('source %s && exec roslaunch swarm_coverage offline.launch robots:=%d sim:=kinematic map:=%s '
               'report:=%s startup_timeout:=%d nodelets:=%s' % (setup, args.robots, args.map, report,
                                                                args.startup_timeout,
                                                                'true' if args.nodelets else 'false'))
    if kind == 'kill':
        # a slower clock (sim s per wall s), so that the victim is surely still on its tour when it dies
        command += ' rate_factor:=4'
    log_path = os.path.join(home, 'roslaunch.log')
    begin = time.time()
    problems = []
    victim = -1
    with open(log_path, 'w') as log:
        launch = subprocess.Popen(['bash', '-c', command], env=env, stdout=log, stderr=subprocess.STDOUT)
        acted = kind == 'clean'
        start_seen_s = None
        deadline = begin + args.run_timeout
        while launch.poll() is None and time.time() < deadline:
            time.sleep(0.2)
            if acted:
                continue
            with open(log_path) as f:
                if 'kernelNode: START to' not in f.read():
                    continue
            start_seen_s = time.time() - begin
            acted = True
            victim = choose_victim(args, home, log_path)
            time.sleep(args.kill_after)
            name = '__name:=quad_%d_offline' % victim
            if kind == 'stall':
                victims = [p for p in members(key) if name in command_line(p)]
                for p in victims:
                    p.send_signal(signal.SIGSTOP)
                time.sleep(args.stall_s)
                for p in victims:
                    p.send_signal(signal.SIGCONT)
                if len(victims) != 1:
                    problems.append('found %d processes named quad_%d_offline' % (len(victims), victim))
            elif args.nodelets:
                # one process for every robot: the host nodelet's fault injection (launch/README.md)
                publish = subprocess.run(
                    ['bash', '-c', 'source %s && exec rostopic pub -1 /offline_quads/kill_robot std_msgs/Int32 '
                     '"data: %d"' % (setup, victim)],
                    env=env, stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, timeout=60)
                if publish.returncode != 0:
                    problems.append('rostopic pub kill_robot failed (%d)' % publish.returncode)
            else:
                victims = [p for p in members(key) if name in command_line(p)]
                kill_all(victims)
                if len(victims) != 1:
                    problems.append('found %d processes named quad_%d_offline' % (len(victims), victim))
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
    summary = {'wall_s': round(wall, 1), 'kind': kind, 'victim': victim, 'clock_drops': clock_drops(log_path)}
    if kind != 'clean':
        summary['acted_at_s'] = None if start_seen_s is None else round(start_seen_s, 1)
        summary['victim_first_plan'] = first_plans(home, log_path).get(victim)
        with open(log_path) as f:
            summary['victim_log'] = [re.sub(r'\x1b\[[0-9;]*m', '', line.strip()) for line in f
                                     if 'robot %d ' % victim in line][:6]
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
        if kind == 'stall':
            # the stalled robot itself may be failed (it was silent longer than sim_clock's drop_after), no other
            if [x for x in failed if x != victim] or [x for x in summary['clock_drops'] if x != victim]:
                problems.append('failures %s, clock drops %s: only robot %d may be' % (failed, summary['clock_drops'],
                                                                                   victim))
        elif failed != ([] if kind == 'clean' else [victim]):
            problems.append('failures %s, expected %s' % (failed, [] if kind == 'clean' else [victim]))
        if not r['coverage']['complete']:
            problems.append('coverage incomplete (ended_by %s)' % r.get('ended_by'))
    if problems:
        with open(log_path) as f:
            summary['log_tail'] = f.read()[-2500:]
    if args.keep:
        summary['kept'] = home
    else:
        shutil.rmtree(home, ignore_errors=True)
    return not problems, json.dumps(summary) + ('' if not problems else '\nPROBLEMS: ' + '; '.join(problems))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--build', default=os.path.join(ROOT, 'build'), help='build folder (default: %(default)s)')
    parser.add_argument('--map', default=os.path.join(ROOT, 'maps', 'free_40x40.txt'))
    parser.add_argument('--robots', type=int, default=50)
    parser.add_argument('--runs', type=int, default=1, help='clean runs (0 false failures expected)')
    parser.add_argument('--kill', action='store_true', help='one more run with a robot killed')
    parser.add_argument('--kill-robot', type=int, default=-1,
                        help='the robot killed or stalled (default -1: the one with the longest first plan)')
    parser.add_argument('--kill-after', type=float, default=0.0, help='wall seconds after START is logged')
    parser.add_argument('--stall', action='store_true',
                        help='one more run with robot KILL_ROBOT stopped for STALL_S wall seconds (process layout)')
    parser.add_argument('--stall-s', type=float, default=7.0, help='wall seconds of the stall')
    parser.add_argument('--keep', action='store_true', help="keep every run's folder (logs, report)")
    parser.add_argument('--nodelets', action='store_true',
                        help='the nodelet layout (one swarm_manager process; the kill through ~kill_robot)')
    parser.add_argument('--busy', type=int, default=2, help='busy loops loading the machine')
    parser.add_argument('--run-timeout', type=float, default=200.0, help='wall seconds per run')
    parser.add_argument('--startup-timeout', type=int, default=150, help="kernelNode's ~startup_timeout")
    args = parser.parse_args()
    if args.stall and args.nodelets:
        parser.error('--stall stops one robot process: it needs the process layout (no --nodelets)')
    args.build = os.path.abspath(args.build)
    busy_key = uuid.uuid4().hex
    busy_env = dict(os.environ)
    busy_env[MARKER] = busy_key
    busy = [subprocess.Popen(['sh', '-c', 'while :; do :; done'], env=busy_env) for _ in range(args.busy)]
    ok_all = True
    try:
        plan = ['clean'] * args.runs + (['kill'] if args.kill else []) + (['stall'] if args.stall else [])
        for k, kind in enumerate(plan):
            ok, line = run_once(args, kind)
            ok_all = ok_all and ok
            print('run %d/%d (%s): %s %s' % (k + 1, len(plan), kind, 'ok' if ok else 'FAILED', line))
            sys.stdout.flush()
    finally:
        for b in busy:
            b.kill()
        kill_all(members(busy_key))
    print('false_failures_test: %s (%d robots, %d busy loops, %s layout)' % (
        'passed' if ok_all else 'FAILED', args.robots, args.busy, 'nodelet' if args.nodelets else 'process'))
    return 0 if ok_all else 1


if __name__ == '__main__':
    sys.exit(main())
