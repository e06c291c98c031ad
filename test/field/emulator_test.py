#!/usr/bin/python3
"""Unit tests of the vehicle emulator's autopilot semantics (issue 12) with a scripted airframe and link:
COMMAND_ACK for every command, OFFBOARD refused until setpoints streamed 1 s, offboard loss -> AUTO.LAND ->
disarm, arming refusal with STATUSTEXT, ArduPilot GUIDED + NAV_TAKEOFF + GCS failsafe, link cut from arming."""
import os
import sys
import unittest

from swarm_coverage_field.emulator import Px4Emulator
from swarm_coverage_field.link_faults import LinkFaults
from swarm_coverage_field.mavlink import mavlink2, new_parser

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'common'))
from mavlink_doubles import FrameCapture  # noqa: E402


class FakeConnection(object):
    def __init__(self):
        self.inbox = []
        self.sent = []

    def recv(self, n=None):
        return self.inbox.pop(0) if self.inbox else b''

    def write(self, data):
        self.sent.append(bytes(data))


class FakeAirframe(object):
    """Moves 1 m/s straight to the target."""

    def __init__(self):
        self.state = {'t': 0.0, 'position': (0.0, 0.0, 0.0), 'velocity': (0.0, 0.0, 0.0), 'yaw': 0.0,
                      'crashed': False}
        self.targets = []

    def step(self, dt, target, yaw):
        self.targets.append(tuple(target))
        p = self.state['position']
        d = [t - q for t, q in zip(target, p)]
        dist = sum(x * x for x in d) ** 0.5
        step = min(dist, 1.0 * dt)
        new = tuple(q + (x / dist * step if dist > 0 else 0.0) for q, x in zip(p, d))
        new = (new[0], new[1], max(0.0, new[2]))  # the ground
        v = tuple((a - b) / dt if dt > 0 else 0.0 for a, b in zip(new, p))
        self.state = dict(self.state, position=new, velocity=v)
        return self.state


class Bridge(object):
    """Frames what a ground station sends; reads what the emulator sent."""

    def __init__(self, emulator, connection):
        self.sink = FrameCapture()
        self.mav = new_parser(255, 190, self.sink)
        self.emulator = emulator
        self.connection = connection
        self.parser = new_parser()
        self.read = 0

    def push(self):
        self.connection.inbox.extend(self.sink.frames)
        self.sink.frames = []

    def command(self, command, *params):
        p = list(params) + [0.0] * (7 - len(params))
        self.mav.send(mavlink2.MAVLink_command_long_message(self.emulator.sysid, 1, command, 0, *p))
        self.push()

    def setpoint(self, n, e, d):
        self.mav.send(mavlink2.MAVLink_set_position_target_local_ned_message(
            0, self.emulator.sysid, 1, mavlink2.MAV_FRAME_LOCAL_NED, 0xDF8, n, e, d, 0, 0, 0, 0, 0, 0, 0.0, 0))
        self.push()

    def heartbeat(self):
        self.mav.send(mavlink2.MAVLink_heartbeat_message(mavlink2.MAV_TYPE_GCS, 8, 0, 0, 4, 3))
        self.push()

    def received(self, kind):
        out = []
        for frame in self.connection.sent:
            self.parser.buf, self.parser.buf_index, self.parser.expected_length = bytearray(), 0, 12
            m = self.parser.parse_char(bytearray(frame))
            if m is not None and m.get_type() == kind:
                out.append(m)
        return out


def make(autopilot='px4', faults=None, refuse=''):
    connection = FakeConnection()
    emulator = Px4Emulator(1, connection, FakeAirframe(), faults or LinkFaults(), refuse_arming=refuse,
                           start_time=0.0, autopilot=autopilot)
    return emulator, Bridge(emulator, connection)


def run(emulator, start, end, each=None, step=0.02):
    t = start
    while t < end - 1e-9:
        t = round(t + step, 6)
        if each:
            each(t)
        emulator.tick(t)
    return t


def acks(bridge, command):
    return [m.result for m in bridge.received('COMMAND_ACK') if m.command == command]


SET_MODE, ARM = mavlink2.MAV_CMD_DO_SET_MODE, mavlink2.MAV_CMD_COMPONENT_ARM_DISARM


class Px4SemanticsTest(unittest.TestCase):
    def test_offboard_refused_until_setpoints_streamed_for_a_second(self):
        e, b = make()
        b.command(SET_MODE, 1, 6, 0)  # OFFBOARD, no stream yet
        run(e, 0.0, 0.1)
        self.assertEqual(acks(b, SET_MODE), [mavlink2.MAV_RESULT_DENIED])
        self.assertIn('Offboard rejected', ' '.join(m.text for m in b.received('STATUSTEXT')))
        t = run(e, 0.1, 0.9, each=lambda t: b.setpoint(0, 0, -2) if round(t * 50) % 5 == 0 else None)
        b.command(SET_MODE, 1, 6, 0)  # 0.8 s of stream: still refused
        t = run(e, t, t + 0.05)
        self.assertEqual(acks(b, SET_MODE)[-1], mavlink2.MAV_RESULT_DENIED)
        t = run(e, t, 1.5, each=lambda t: b.setpoint(0, 0, -2) if round(t * 50) % 5 == 0 else None)
        b.command(SET_MODE, 1, 6, 0)
        b.command(ARM, 1)
        run(e, t, t + 0.05)
        self.assertEqual(acks(b, SET_MODE)[-1], mavlink2.MAV_RESULT_ACCEPTED)
        self.assertEqual(acks(b, ARM), [mavlink2.MAV_RESULT_ACCEPTED])
        self.assertEqual((e.mode, e.armed), ('OFFBOARD', True))

    def test_offboard_loss_lands_and_disarms(self):
        e, b = make()
        stream = lambda t: b.setpoint(0, 0, -2) if round(t * 50) % 5 == 0 else None  # noqa: E731
        t = run(e, 0.0, 1.5, each=stream)
        b.command(SET_MODE, 1, 6, 0)
        b.command(ARM, 1)
        t = run(e, t, 5.0, each=stream)
        self.assertAlmostEqual(e.airframe.state['position'][2], 2.0, places=1)
        t = run(e, t, 5.9)  # setpoints stop at 4.98 s: 0.9 s later still OFFBOARD
        self.assertEqual(e.mode, 'OFFBOARD')
        t = run(e, t, 6.1)
        self.assertEqual(e.mode, 'AUTO.LAND')
        run(e, t, 12.0)
        names = [x['event'] for x in e.events]
        self.assertEqual(names[-4:], ['failsafe', 'mode', 'landed', 'disarmed'])
        self.assertFalse(e.armed)
        self.assertTrue(e.summary()['landed_by_failsafe'])
        self.assertLess(e.airframe.state['position'][2], 0.15)

    def test_arming_refusal_sends_statustext_then_denied(self):
        e, b = make(refuse='battery too low')
        b.command(ARM, 1)
        run(e, 0.0, 0.1)
        self.assertEqual(acks(b, ARM), [mavlink2.MAV_RESULT_DENIED])
        self.assertEqual([m.text for m in b.received('STATUSTEXT')], ['Arming denied: battery too low'])
        self.assertFalse(e.armed)

    def test_commands_for_another_system_are_ignored(self):
        e, b = make()
        b.mav.send(mavlink2.MAVLink_command_long_message(7, 1, ARM, 0, 1, 0, 0, 0, 0, 0, 0))
        b.push()
        run(e, 0.0, 0.1)
        self.assertEqual(acks(b, ARM), [])
        self.assertFalse(e.armed)

    def test_unknown_command_is_unsupported(self):
        e, b = make()
        b.command(mavlink2.MAV_CMD_DO_SET_SERVO, 1, 1500)
        run(e, 0.0, 0.1)
        self.assertEqual(acks(b, mavlink2.MAV_CMD_DO_SET_SERVO), [mavlink2.MAV_RESULT_UNSUPPORTED])

    def test_link_cut_counts_from_arming(self):
        e, b = make(faults=LinkFaults(cut_at=1.0))
        t = run(e, 0.0, 2.0)
        sent_before = len(b.connection.sent)
        self.assertGreater(sent_before, 30)  # heartbeats and telemetry flow before arming
        b.command(ARM, 1)
        t = run(e, t, 3.0)
        sent_armed = len(b.connection.sent)
        self.assertGreater(sent_armed, sent_before + 15)  # the link works while armed, before the cut
        run(e, t, 5.0)
        self.assertEqual(len(b.connection.sent), sent_armed)  # cut from 1 s after arming at 2.0 s
        self.assertGreater(e.outgoing.counts['cut'], 0)


class ArduPilotSemanticsTest(unittest.TestCase):
    def test_nothing_streams_until_asked(self):
        e, b = make('ardupilot')
        run(e, 0.0, 2.0)
        self.assertEqual(b.received('LOCAL_POSITION_NED'), [])
        self.assertEqual(len(b.received('HEARTBEAT')), 2)
        self.assertEqual(b.received('HEARTBEAT')[0].autopilot, mavlink2.MAV_AUTOPILOT_ARDUPILOTMEGA)
        b.command(mavlink2.MAV_CMD_SET_MESSAGE_INTERVAL, mavlink2.MAVLINK_MSG_ID_LOCAL_POSITION_NED, 50000)
        run(e, 2.0, 3.0)
        self.assertGreaterEqual(len(b.received('LOCAL_POSITION_NED')), 18)  # 20 Hz

    def test_guided_takeoff_then_targets_then_gcs_failsafe(self):
        e, b = make('ardupilot')
        b.heartbeat()
        b.command(SET_MODE, 1, 4)  # GUIDED
        b.command(ARM, 1)
        t = run(e, 0.0, 1.0)
        self.assertEqual(e.mode_name(), 'GUIDED')
        self.assertLess(e.airframe.state['position'][2], 0.01)  # armed, waits on the ground
        b.command(mavlink2.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 2.0)
        t = run(e, t, 4.0, each=lambda t: b.heartbeat() if round(t * 50) % 50 == 0 else None)
        self.assertAlmostEqual(e.airframe.state['position'][2], 2.0, places=1)
        b.setpoint(1.0, 0.0, -2.0)  # 1 m north
        t = run(e, t, 7.0, each=lambda t: b.heartbeat() if round(t * 50) % 50 == 0 else None)
        self.assertAlmostEqual(e.airframe.state['position'][1], 1.0, places=1)  # ENU y = north
        self.assertEqual(e.mode_name(), 'GUIDED')  # the last target is held without a stream
        t = run(e, t, 11.5)  # no GCS heartbeat since 6.98 s: failsafe after 5 s
        self.assertEqual(e.mode_name(), 'GUIDED')
        t = run(e, t, 12.5)
        self.assertEqual(e.mode_name(), 'LAND')
        self.assertEqual([x['event'] for x in e.events if x['event'] == 'failsafe'], ['failsafe'])


if __name__ == '__main__':
    unittest.main()
