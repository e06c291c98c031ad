#!/usr/bin/python3
"""rostest checker of the ground station's mission commands (issue 14 item 2), sent the way the console sends
them: the `mission_command` service of the mission node (coverage monitor online, kernelNode offline), never to
the robots directly. It watches what the swarm does on quad_<i>/pose and quadCtrlSignal.

Sequence (wall-time limits generous for a loaded machine; STOP_LIMIT is the stated hold-stop time):
  launched with start_held:=true: the drones stay put until `start`, then move (offline: a second start is
    refused);
  the drones move; a bad drone id and an unknown command are refused (accepted false), nothing changes;
  `hold`: within STOP_LIMIT s every pose is still (less than STILL m over STILL_S s) and stays so;
  `resume`: the drones move again;
  `replan_without` the last drone: online, that drone stops and the others go on; offline, the answer's plan id
    is new and a REPLAN with it appears on quadCtrlSignal;
  the end command (~finish: return | land): the report says ended_by return / land, and every drone reaches
    its start (x/y within 0.35 m) / gets below 0.3 m, and stays.

Private params: ~robots, ~report, ~mode (online | offline), ~finish (return | land), ~wait (s wall for the
report, default 300)."""
import math
import sys
import threading
import time
import unittest

import rospy
from geometry_msgs.msg import PoseStamped

from report_checks import run_checker, wait_for_report
from swarm_coverage.msg import QuadCtrlSignal
from swarm_coverage.srv import MissionCommand

PKG = 'swarm_coverage'
STOP_LIMIT = 30.0   # [s wall] from `hold` to every pose still
MOVE_LIMIT = 60.0   # [s wall] to see a drone move (after start, resume)
STILL = 0.05        # [m]
STILL_S = 2.0       # [s wall]


class Swarm:
    """The latest poses (with wall times) and the REPLANs seen on quadCtrlSignal."""

    def __init__(self, robots):
        self.lock = threading.Lock()
        self.history = [[] for _ in range(robots)]
        self.replans = []
        self.subs = [rospy.Subscriber('quad_%d/pose' % i, PoseStamped, self.on_pose, i, queue_size=50)
                     for i in range(robots)]
        self.subs.append(rospy.Subscriber('quadCtrlSignal', QuadCtrlSignal, self.on_ctrl, queue_size=100))

    def on_pose(self, msg, i):
        p = msg.pose.position
        with self.lock:
            self.history[i].append((time.monotonic(), p.x, p.y, p.z))
            del self.history[i][:-2000]

    def on_ctrl(self, msg):
        if msg.command == QuadCtrlSignal.REPLAN:
            with self.lock:
                self.replans.append(msg.plan_id)

    def position(self, i):
        with self.lock:
            return self.history[i][-1][1:] if self.history[i] else None

    def still(self, i, seconds=STILL_S):
        """True when drone i moved less than STILL over the last `seconds` (and has poses that old)."""
        now = time.monotonic()
        with self.lock:
            h = self.history[i]
            if not h or h[0][0] > now - seconds:
                return False
            window = [p for p in h if p[0] >= now - seconds] or [h[-1]]
        x, y, z = window[-1][1:]
        return all(math.dist((x, y, z), p[1:]) < STILL for p in window)

    def travelled_since(self, i, origin):
        here = self.position(i)
        return 0.0 if here is None or origin is None else math.dist(here, origin)


def wait_until(what, limit, probe):
    deadline = time.monotonic() + limit
    while time.monotonic() < deadline and not rospy.is_shutdown():
        if probe():
            return time.monotonic()
        time.sleep(0.1)
    raise AssertionError('%s: not within %.0f s wall' % (what, limit))


class MissionCommands(unittest.TestCase):
    def test_commands_go_through_the_mission_node_and_the_swarm_acts(self):
        robots = rospy.get_param('~robots')
        mode = rospy.get_param('~mode')
        finish = rospy.get_param('~finish')
        swarm = Swarm(robots)
        rospy.wait_for_service('mission_command', timeout=120)
        command = rospy.ServiceProxy('mission_command', MissionCommand)
        everyone = range(robots)
        wait_until('a pose from every drone', 120, lambda: all(swarm.position(i) for i in everyone))

        # launched with start_held: nobody moves (online: beyond the take-off to the start) before `start`
        wait_until('the drones wait for start', 120, lambda: all(swarm.still(i, 3.0) for i in everyone))
        waiting = [swarm.position(i) for i in everyone]
        time.sleep(2.0)
        self.assertTrue(all(swarm.travelled_since(i, waiting[i]) < STILL for i in everyone), 'no move before start')
        self.assertTrue(command('start', -1).accepted)
        if mode == 'offline':
            self.assertFalse(command('start', -1).accepted, 'a second start is refused')

        origins = [swarm.position(i) for i in everyone]
        wait_until('the drones move', MOVE_LIMIT,
                   lambda: all(swarm.travelled_since(i, origins[i]) > 0.5 for i in everyone))

        for bad in (('replan_without', robots), ('replan_without', -1), ('fly_away', 0), ('HOLD', -1)):
            answer = command(*bad)
            self.assertFalse(answer.accepted, bad)
            self.assertTrue(answer.message, 'a refusal says why')

        sent = time.monotonic()
        answer = command('hold', -1)
        self.assertTrue(answer.accepted, answer.message)
        stopped = wait_until('every drone still after hold', STOP_LIMIT + STILL_S,
                             lambda: all(swarm.still(i) for i in everyone))
        rospy.loginfo('mission_commands_checker: hold: every pose still %.1f s after the command', stopped - sent)
        time.sleep(2.0)
        self.assertTrue(all(swarm.still(i) for i in everyone), 'the drones stay held')

        held = [swarm.position(i) for i in everyone]
        self.assertTrue(command('resume', -1).accepted)
        wait_until('a drone moves after resume', MOVE_LIMIT,
                   lambda: any(swarm.travelled_since(i, held[i]) > 0.5 for i in everyone))

        dropped = robots - 1
        answer = command('replan_without', dropped)
        self.assertTrue(answer.accepted, answer.message)
        if mode == 'offline':
            self.assertGreater(answer.plan_id, 1, 'a new plan id')
            wait_until('REPLAN %d on quadCtrlSignal' % answer.plan_id, 30,
                       lambda: answer.plan_id in swarm.replans)
        wait_until('drone %d stops after replan_without' % dropped, STOP_LIMIT + STILL_S,
                   lambda: swarm.still(dropped))
        others = [swarm.position(i) for i in range(dropped)]
        wait_until('the others go on', MOVE_LIMIT,
                   lambda: any(swarm.travelled_since(i, others[i]) > 0.5 for i in range(dropped)))
        self.assertFalse(command('replan_without', dropped).accepted if mode == 'offline' else False,
                         'a drone already left out cannot be left out again')

        self.assertTrue(command(finish, -1).accepted)
        report = wait_for_report(rospy.get_param('~report'), rospy.get_param('~wait', 300))
        self.assertIsNotNone(report, 'no report')
        self.assertEqual(report['ended_by'], finish)
        # the mission node ends once its live robots are there; a left-out (offline: failed) one may still be
        # on its way, so every drone gets 60 s more
        width, height = report['map']['width'], report['map']['height']
        for r in report['robots']:
            start = r['path'][0]
            # cell (row, col) centre: x = col + 0.5, y = height - row - 0.5 (1 m cells, origin 0)
            cx, cy = start % width + 0.5, height - start // width - 0.5
            if finish == 'land':
                wait_until('drone %d on the ground' % r['id'], 60, lambda: swarm.position(r['id'])[2] < 0.3)
            else:
                wait_until('drone %d at its start %d' % (r['id'], start), 60,
                           lambda: math.hypot(swarm.position(r['id'])[0] - cx, swarm.position(r['id'])[1] - cy) < 0.35)
        wait_until('every drone still there', 30, lambda: all(swarm.still(i) for i in everyone))


if __name__ == '__main__':
    rospy.init_node('mission_commands_checker')
    run_checker(PKG, 'mission_commands', MissionCommands, sys.argv)
