#!/usr/bin/python3
"""Unit tests of the receive path (issue 12): ReceiveFilter and MavlinkVehicleLink.feed fed random bytes,
truncated frames, foreign system ids, replayed and old sequence numbers: each drop counted by cause, no exception
escapes, and nothing dropped changes the vehicle's telemetry."""
import os
import random
import sys
import unittest

from swarm_coverage_field.mavlink import mavlink2, new_parser
from swarm_coverage_field.mavlink_link import MavlinkVehicleLink
from swarm_coverage_field.receive_filter import DROP_CAUSES, ReceiveFilter

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'common'))
from mavlink_doubles import FrameCapture, NullConnection  # noqa: E402


def framer(sysid=1, compid=1):
    sink = FrameCapture()
    return new_parser(sysid, compid, sink), sink


def heartbeat(mav):
    mav.send(mavlink2.MAVLink_heartbeat_message(mavlink2.MAV_TYPE_QUADROTOR, mavlink2.MAV_AUTOPILOT_PX4, 0, 0, 3, 3))


def position(mav, x):
    mav.send(mavlink2.MAVLink_local_position_ned_message(0, x, 0.0, -1.0, 0.0, 0.0, 0.0))


class ReceiveFilterTest(unittest.TestCase):
    def setUp(self):
        self.filter = ReceiveFilter(vehicle_sysid=1, own_sysid=255)
        self.mav, self.sink = framer()

    def drops(self):
        return {c: n for c, n in self.filter.drops.items() if n}

    def test_valid_frames_pass(self):
        heartbeat(self.mav)
        position(self.mav, 2.0)
        out = [m for f in self.sink.frames for m in self.filter.accept(f, 0.0)]
        self.assertEqual([m.get_type() for m in out], ['HEARTBEAT', 'LOCAL_POSITION_NED'])
        self.assertEqual(self.drops(), {})
        self.assertEqual(self.filter.accepted, 2)

    def test_two_frames_in_one_datagram(self):
        heartbeat(self.mav)
        heartbeat(self.mav)
        out = self.filter.accept(self.sink.frames[0] + self.sink.frames[1], 0.0)
        self.assertEqual(len(out), 2)
        self.assertEqual(self.filter.datagrams, 1)

    def test_random_bytes_are_malformed(self):
        rng = random.Random(12)
        for _ in range(2000):
            datagram = bytes(rng.getrandbits(8) for _ in range(rng.randint(0, 300)))
            self.assertEqual(self.filter.accept(datagram, 0.0), [])
        self.assertEqual(self.filter.accepted, 0)
        self.assertGreater(self.filter.drops['malformed'], 1000)
        self.assertEqual(self.filter.drops['foreign_sysid'], 0)

    def test_random_bytes_after_a_magic_byte(self):
        rng = random.Random(5)
        for _ in range(2000):
            body = bytes(rng.getrandbits(8) for _ in range(rng.randint(0, 60)))
            self.assertEqual(self.filter.accept(b'\xfd' + body, 0.0), [])
        self.assertEqual(self.filter.accepted, 0)
        self.assertGreater(self.filter.drops['malformed'] + self.filter.drops['truncated'], 1900)

    def test_truncated_frame(self):
        position(self.mav, 1.0)
        frame = self.sink.frames[0]
        self.assertEqual(self.filter.accept(frame[:-3], 0.0), [])
        self.assertEqual(self.drops(), {'truncated': 1})
        self.assertEqual(self.filter.accept(frame[:5], 0.0), [])
        self.assertEqual(self.drops(), {'truncated': 2})
        # the parser starts afresh with the next datagram
        position(self.mav, 1.0)
        self.assertEqual(len(self.filter.accept(self.sink.frames[1], 0.0)), 1)

    def test_bad_checksum(self):
        position(self.mav, 1.0)
        frame = bytearray(self.sink.frames[0])
        frame[12] ^= 0x40  # a payload byte: the CRC no longer matches
        self.assertEqual(self.filter.accept(bytes(frame), 0.0), [])
        self.assertEqual(self.drops(), {'malformed': 1})

    def test_foreign_system_id(self):
        other, sink = framer(sysid=7)
        heartbeat(other)
        self.assertEqual(self.filter.accept(sink.frames[0], 0.0), [])
        self.assertEqual(self.drops(), {'foreign_sysid': 1})

    def test_frame_for_another_system(self):
        self.mav.send(mavlink2.MAVLink_command_ack_message(400, 0, 0, 0, 254, 190))  # target_system 254, not 255
        self.mav.send(mavlink2.MAVLink_command_ack_message(400, 0, 0, 0, 255, 190))
        self.assertEqual(self.filter.accept(self.sink.frames[0], 0.0), [])
        self.assertEqual(len(self.filter.accept(self.sink.frames[1], 0.0)), 1)
        self.assertEqual(self.drops(), {'other_target': 1})

    def test_replayed_frame_is_a_duplicate(self):
        for x in range(3):
            position(self.mav, x)
        f = self.sink.frames
        for frame in (f[0], f[1], f[1], f[2], f[0]):
            self.filter.accept(frame, 0.0)
        self.assertEqual(self.filter.accepted, 3)
        self.assertEqual(self.drops(), {'duplicate': 2})

    def test_old_frame_is_out_of_order_and_missing_ones_are_gaps(self):
        for x in range(5):
            position(self.mav, x)
        f = self.sink.frames  # seq 0..4
        for frame in (f[0], f[1], f[4], f[2], f[3]):
            self.filter.accept(frame, 0.0)
        self.assertEqual(self.filter.accepted, 3)
        self.assertEqual(self.drops(), {'out_of_order': 2})
        self.assertEqual(self.filter.gaps, 2)

    def test_sequence_wraps_at_256(self):
        for x in range(260):
            position(self.mav, x)
        for frame in self.sink.frames:
            self.filter.accept(frame, 0.0)
        self.assertEqual(self.filter.accepted, 260)
        self.assertEqual(self.drops(), {})

    def test_resynchronises_on_a_restarted_sender(self):
        for x in range(100):
            position(self.mav, x)
        for frame in self.sink.frames:
            self.filter.accept(frame, 0.0)
        restarted, sink = framer()  # seq from 0 again: 100 behind
        for x in range(20):
            position(restarted, x)
        passed = sum(len(self.filter.accept(frame, 1.0)) for frame in sink.frames)
        self.assertEqual(self.filter.drops['out_of_order'], self.filter.resync_after - 1)
        self.assertEqual(passed, 20 - (self.filter.resync_after - 1))

    def test_replayed_old_frames_never_resynchronise(self):
        # found by scripts/fuzz-field: eight old frames in a row used to make the filter follow them
        for x in range(100):
            position(self.mav, x)
        for frame in self.sink.frames:
            self.filter.accept(frame, 0.0)
        old = [self.sink.frames[k] for k in (50, 52, 51, 54, 53, 56, 55, 58, 57, 59, 40, 41)]
        for _ in range(5):
            for frame in old:
                self.assertEqual(self.filter.accept(frame, 0.5), [])
            for frame in self.sink.frames[60:64]:
                self.filter.accept(frame, 0.5)  # four old frames in sequence: fewer than resync_after
        self.assertEqual(self.filter.accepted, 100)

    def test_stale_stream_accepts_any_sequence(self):
        position(self.mav, 0.0)
        position(self.mav, 1.0)
        self.filter.accept(self.sink.frames[1], 0.0)
        self.assertEqual(len(self.filter.accept(self.sink.frames[0], 10.0)), 1)  # 10 s later: a new stream

    def test_figures_name_every_cause(self):
        self.assertEqual(sorted(self.filter.figures()['dropped']), sorted(DROP_CAUSES))


class LinkReceivePathTest(unittest.TestCase):
    def test_drops_never_move_the_vehicle(self):
        link = MavlinkVehicleLink('unused', 1, 'px4', connection=NullConnection())
        rng = random.Random(3)
        other, other_sink = framer(sysid=9)
        position(other, 50.0)
        mav, sink = framer()
        position(mav, 3.0)
        good = sink.frames[0]
        for _ in range(500):
            link.feed(bytes(rng.getrandbits(8) for _ in range(rng.randint(1, 80))), 0.0)
            link.feed(good[:rng.randint(1, len(good) - 1)], 0.0)
            link.feed(other_sink.frames[0], 0.0)
        self.assertIsNone(link.telemetry.position_ned)
        link.feed(good, 0.0)
        link.feed(good, 0.0)  # replayed
        self.assertEqual(link.telemetry.position_ned, (3.0, 0.0, -1.0))
        figures = link.link_figures()
        self.assertEqual(figures['accepted'], 1)
        self.assertEqual(figures['dropped']['duplicate'], 1)
        self.assertEqual(figures['dropped']['foreign_sysid'], 500)
        self.assertGreaterEqual(figures['dropped']['truncated'], 500)

    def test_heartbeat_decodes_px4_mode_and_armed(self):
        link = MavlinkVehicleLink('unused', 1, 'px4', connection=NullConnection())
        mav, sink = framer()
        mav.send(mavlink2.MAVLink_heartbeat_message(2, 12, 128 | 1, 6 << 16, 4, 3))  # armed, OFFBOARD
        mav.send(mavlink2.MAVLink_heartbeat_message(2, 12, 1, (4 << 16) | (6 << 24), 3, 3))  # AUTO.LAND
        link.feed(sink.frames[0], 5.0)
        self.assertEqual((link.telemetry.armed, link.telemetry.mode, link.telemetry.last_heartbeat),
                         (True, 'OFFBOARD', 5.0))
        link.feed(sink.frames[1], 6.0)
        self.assertEqual((link.telemetry.armed, link.telemetry.mode), (False, 'AUTO.LAND'))


if __name__ == '__main__':
    unittest.main()
