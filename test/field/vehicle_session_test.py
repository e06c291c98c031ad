#!/usr/bin/python3
"""Unit tests of VehicleSession, the bridge's per-vehicle sequence (issue 12), on a scripted fake VehicleLink and
a hand-driven clock: the PX4 and ArduPilot command orders, refusals reported with MAV_RESULT and STATUSTEXT,
retries, the lost/recovered link and its failsafe, setpoint rate and frames."""
import unittest

from swarm_coverage_field.coordinates import LocalFrame
from swarm_coverage_field.vehicle_link import CommandAck, VehicleLink
from swarm_coverage_field.vehicle_session import (LINK_CONNECTING, LINK_LOST, LINK_RECOVERED, LINK_UP,
                                                  SessionTiming, VehicleConfig, VehicleSession)

COMMAND_IDS = {'arm': 400, 'disarm': 400, 'offboard': 176, 'land': 176, 'rtl': 176, 'hold': 176, 'takeoff': 22}


class FakeLink(VehicleLink):
    """Answers commands as told: `answers` maps a command name to a MAV_RESULT (None: never answers)."""

    def __init__(self):
        VehicleLink.__init__(self)
        self.commands = []   # (time, name)
        self.setpoints = []  # (time, ned, yaw)
        self.answers = {}
        self.status_on_refusal = ''
        self.now = 0.0
        self.heartbeats = True

    def poll(self, now):
        self.now = now
        if self.heartbeats:
            self.telemetry.last_heartbeat = now
        return 0

    def send_heartbeat(self):
        pass

    def request_telemetry(self, rates_hz):
        self.commands.append((self.now, 'request_telemetry'))

    def send_position_target(self, ned, yaw_ned):
        self.setpoints.append((self.now, ned, yaw_ned))

    def send_command(self, name, params=()):
        self.commands.append((self.now, name))
        result = self.answers.get(name, 0)
        if name == 'offboard' and result == 0:
            self.telemetry.mode = 'OFFBOARD' if self.autopilot == 'px4' else 'GUIDED'
        if result is not None:
            if result != 0 and self.status_on_refusal:
                self.telemetry.status_texts.append((self.now, 2, self.status_on_refusal))
            self.acks.append(CommandAck(COMMAND_IDS[name], result, 'MAV_RESULT_DENIED' if result == 2 else
                                        'MAV_RESULT_%d' % result, self.now))
        return COMMAND_IDS[name]

    def link_figures(self):
        return {'datagrams': 0, 'accepted': 0, 'gaps': 0, 'dropped': {}}


def make(autopilot='px4', failsafe='land'):
    link = FakeLink()
    link.autopilot = autopilot
    config = VehicleConfig(0, 'fake', 1, autopilot, (10.0, 20.0, 0.0), 2.0, failsafe=failsafe)
    return VehicleSession(config, link, LocalFrame(config.origin), SessionTiming(link_timeout=3.0), 0.0), link


def run(session, link, until, step=0.02, start=None, climb=True):
    t = start if start is not None else link.now
    while t < until - 1e-9:
        t = round(t + step, 6)
        if climb and session.phase == 'climbing':
            link.telemetry.position_ned = (0.0, 0.0, -2.0)
        session.tick(t)
    return t


def names(link):
    return [n for _, n in link.commands if n != 'request_telemetry']


class VehicleSessionTest(unittest.TestCase):
    def test_px4_streams_before_offboard_then_arms(self):
        s, link = make()
        link.telemetry.position_ned = (0.0, 0.0, 0.0)
        run(s, link, 1.0)
        self.assertEqual(names(link), [])  # still streaming the take-off setpoint
        self.assertEqual(s.phase, 'takeoff')
        self.assertEqual(link.setpoints[0][1], (0.0, 0.0, -2.0))  # current x, y at the flight height (NED up is -)
        run(s, link, 3.0)
        self.assertEqual(names(link), ['offboard', 'arm'])
        offboard_at = [t for t, n in link.commands if n == 'offboard'][0]
        first_setpoint = link.setpoints[0][0]
        self.assertGreaterEqual(offboard_at - first_setpoint, 1.5 - 1e-6)  # ~offboard_warmup of stream first
        self.assertEqual(s.phase, 'flying')
        self.assertEqual(s.link_state, LINK_UP)

    def test_flying_streams_the_target_in_the_local_frame_at_the_rate(self):
        s, link = make()
        link.telemetry.position_ned = (0.0, 0.0, 0.0)
        run(s, link, 3.0)
        s.set_target((12.0, 25.0, 2.0))  # map ENU; origin (10, 20, 0): local ENU (2, 5, 2) = NED (5, 2, -2)
        count = len(link.setpoints)
        run(s, link, 13.0)
        self.assertEqual(link.setpoints[-1][1], (5.0, 2.0, -2.0))
        rate = (len(link.setpoints) - count) / 10.0
        self.assertAlmostEqual(rate, 20.0, delta=0.5)

    def test_ardupilot_guided_arm_takeoff(self):
        s, link = make('ardupilot')
        link.telemetry.position_ned = (0.0, 0.0, 0.0)
        run(s, link, 1.0, climb=False)
        self.assertEqual(names(link), ['offboard', 'arm', 'takeoff'])  # 'offboard' is GUIDED for ArduPilot
        self.assertEqual(s.phase, 'climbing')
        self.assertEqual(link.setpoints, [])  # no setpoints before nor during the take-off
        run(s, link, 2.0)
        self.assertEqual(s.phase, 'flying')
        self.assertGreater(len(link.setpoints), 0)

    def test_arming_refusal_is_reported_with_result_and_statustext(self):
        s, link = make()
        link.telemetry.position_ned = (0.0, 0.0, 0.0)
        link.answers['arm'] = 2
        link.status_on_refusal = 'Arming denied: battery too low'
        run(s, link, 4.0)
        self.assertEqual(s.phase, 'failed')
        self.assertEqual(s.error, "arm refused: MAV_RESULT_DENIED (STATUSTEXT 'Arming denied: battery too low')")
        self.assertFalse(s.in_plan)

    def test_refusal_without_statustext_waits_then_says_so(self):
        s, link = make()
        link.telemetry.position_ned = (0.0, 0.0, 0.0)
        link.answers['offboard'] = 2
        run(s, link, 1.8)
        self.assertNotEqual(s.phase, 'failed')  # the STATUSTEXT grace
        run(s, link, 4.0)
        self.assertEqual(s.error, 'offboard refused: MAV_RESULT_DENIED (no STATUSTEXT)')

    def test_unanswered_command_is_retried_then_fails(self):
        s, link = make()
        link.telemetry.position_ned = (0.0, 0.0, 0.0)
        link.answers['offboard'] = None
        run(s, link, 10.0)
        self.assertEqual(names(link), ['offboard'] * 5)
        self.assertEqual(s.phase, 'failed')
        self.assertIn('no COMMAND_ACK after 5 attempts', s.error)

    def test_no_heartbeat_fails_after_connect_timeout(self):
        s, link = make()
        link.heartbeats = False
        s.timing.connect_timeout = 5.0
        run(s, link, 4.0)
        self.assertEqual((s.link_state, s.phase), (LINK_CONNECTING, 'connecting'))
        run(s, link, 6.0)
        self.assertEqual(s.phase, 'failed')
        self.assertIn('no HEARTBEAT from system 1', s.error)

    def test_silent_heartbeat_is_lost_for_good_and_recovery_commands_the_failsafe(self):
        s, link = make(failsafe='rtl')
        link.telemetry.position_ned = (0.0, 0.0, 0.0)
        run(s, link, 3.0)
        self.assertEqual(s.phase, 'flying')
        self.assertIsNotNone(s.pose_map())
        link.heartbeats = False
        run(s, link, 5.9)
        self.assertEqual(s.link_state, LINK_UP)  # 2.9 s of silence < link_timeout 3 s
        run(s, link, 6.1)
        self.assertEqual(s.link_state, LINK_LOST)
        self.assertIsNone(s.pose_map())
        self.assertFalse(s.in_plan)
        streamed = len(link.setpoints)
        run(s, link, 8.0)
        self.assertEqual(len(link.setpoints), streamed)  # no setpoints to a lost vehicle: its failsafe acts
        link.heartbeats = True
        run(s, link, 9.0)
        self.assertEqual(s.link_state, LINK_RECOVERED)
        self.assertEqual(names(link)[-1], 'rtl')
        self.assertEqual(s.end_result, 'failsafe accepted')
        run(s, link, 12.0)
        self.assertEqual(s.link_state, LINK_RECOVERED)  # never back in the plan
        self.assertFalse(s.in_plan)

    def test_leaving_offboard_takes_the_vehicle_out_of_the_plan(self):
        s, link = make()
        link.telemetry.position_ned = (0.0, 0.0, 0.0)
        run(s, link, 3.0)
        self.assertEqual(s.phase, 'flying')
        link.telemetry.mode = 'AUTO.LAND'  # its offboard-loss failsafe, or a pilot's switch
        run(s, link, 4.9)
        self.assertTrue(s.in_plan)  # within mode_grace (2 s): a heartbeat may lag
        run(s, link, 5.1)
        self.assertEqual(s.phase, 'out_of_plan')
        self.assertEqual(s.error, 'left OFFBOARD: mode AUTO.LAND')
        self.assertFalse(s.in_plan)
        streamed = len(link.setpoints)
        run(s, link, 7.0)
        self.assertEqual(len(link.setpoints), streamed)
        s.end(7.0)
        self.assertEqual(names(link)[-1], 'arm')  # no end action for a vehicle out of the plan

    def test_end_lands(self):
        s, link = make()
        link.telemetry.position_ned = (0.0, 0.0, 0.0)
        run(s, link, 3.0)
        s.end(3.0)
        run(s, link, 3.5)
        self.assertEqual(names(link)[-1], 'land')
        self.assertEqual((s.phase, s.end_result), ('ended', 'accepted'))


if __name__ == '__main__':
    unittest.main()
