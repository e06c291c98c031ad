#!/usr/bin/python3
"""Fuzz target of the field bridge's receive path (issue 12), run by scripts/fuzz-field: a seeded mutation fuzzer
in the manner of libFuzzer (corpus of valid MAVLink 2 frames made with pymavlink, plus saved inputs; mutations:
bit flips, byte changes, truncation, insertion, splicing, duplication, header fields). Every input goes through
MavlinkVehicleLink.feed (ReceiveFilter + message handling). A failure is an exception escaping, a counter out of
balance, or telemetry that a dropped datagram changed; its input is saved to ARTIFACTS/crash-<sha1> and the
fuzzer exits 1.
usage: field_receive_fuzz.py --seconds S --corpus DIR --artifacts DIR [--seed K]"""
import argparse
import hashlib
import os
import random
import sys
import time

from swarm_coverage_field.mavlink import mavlink2, new_parser
from swarm_coverage_field.mavlink_link import MavlinkVehicleLink

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'common'))
from mavlink_doubles import FrameCapture, NullConnection  # noqa: E402


def seed_frames():
    """Valid frames of every message the bridge reads, from the vehicle (sysid 1) and from a stranger (sysid 9)."""
    frames = []
    for sysid in (1, 9):
        sink = FrameCapture()
        mav = new_parser(sysid, 1, sink)
        for _ in range(3):
            mav.send(mavlink2.MAVLink_heartbeat_message(2, 12, 129, 6 << 16, 4, 3))
            mav.send(mavlink2.MAVLink_local_position_ned_message(1000, 1.0, 2.0, -3.0, 0.1, 0.2, 0.3))
            mav.send(mavlink2.MAVLink_global_position_int_message(1000, 444056000, 89463000, 12000, 2000, 1, 2, 3, 9000))
            mav.send(mavlink2.MAVLink_sys_status_message(0, 0, 0, 500, 16800, -1, 90, 0, 0, 0, 0, 0, 0))
            mav.send(mavlink2.MAVLink_statustext_message(2, b'Arming denied: test'))
            mav.send(mavlink2.MAVLink_command_ack_message(400, 2, 0, 0, 255, 190))
        frames.extend(sink.frames)
    return frames


def mutate(rng, data, pool):
    data = bytearray(data)
    for _ in range(rng.randint(1, 4)):
        choice = rng.randrange(8)
        if choice == 0 and data:
            i = rng.randrange(len(data))
            data[i] ^= 1 << rng.randrange(8)
        elif choice == 1 and data:
            data[rng.randrange(len(data))] = rng.getrandbits(8)
        elif choice == 2 and data:
            del data[rng.randrange(len(data)):]
        elif choice == 3:
            i = rng.randint(0, len(data))
            data[i:i] = bytes(rng.getrandbits(8) for _ in range(rng.randint(1, 16)))
        elif choice == 4:
            data += rng.choice(pool)
        elif choice == 5 and len(data) > 10:
            data[rng.choice([1, 2, 3, 4, 5, 6, 7, 8, 9])] = rng.choice([0, 1, 9, 255, rng.getrandbits(8)])
        elif choice == 6:
            data = bytearray(rng.choice(pool)) + data
        elif choice == 7 and data:
            i = rng.randrange(len(data))
            data[i:i] = data[i:i + rng.randint(1, 32)]
    return bytes(data[:4096])


def check(data):
    """Feeds `data`; raises AssertionError on a broken invariant (exceptions escape to the caller)."""
    link = MavlinkVehicleLink('unused', 1, 'px4', connection=NullConnection())
    before = (link.telemetry.position_ned, link.telemetry.mode, link.telemetry.armed)
    link.feed(data, 1.0)
    f = link.filter
    assert f.datagrams == 1, f.datagrams
    assert all(n >= 0 for n in f.drops.values()), f.drops
    if f.accepted == 0:
        after = (link.telemetry.position_ned, link.telemetry.mode, link.telemetry.armed)
        assert after == before, 'a datagram with no accepted frame changed the telemetry: %r' % (after,)
    if link.telemetry.position_ned is not None:
        assert len(link.telemetry.position_ned) == 3
    # replaying the same datagram must not be accepted again
    accepted = f.accepted
    link.feed(data, 1.0)
    assert f.accepted == accepted, 'a replayed datagram was accepted again'


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument('--seconds', type=float, required=True)
    parser.add_argument('--corpus', required=True)
    parser.add_argument('--artifacts', required=True)
    parser.add_argument('--seed', type=int, default=1)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    os.makedirs(args.corpus, exist_ok=True)
    os.makedirs(args.artifacts, exist_ok=True)
    pool = seed_frames()
    for name in sorted(os.listdir(args.corpus)):
        with open(os.path.join(args.corpus, name), 'rb') as f:
            pool.append(f.read())
    deadline = time.monotonic() + args.seconds
    runs = failures = 0
    kept = set()
    while time.monotonic() < deadline:
        data = mutate(rng, rng.choice(pool), pool)
        runs += 1
        try:
            check(data)
        except Exception as e:  # noqa: B902 - every escape is a finding
            failures += 1
            digest = hashlib.sha1(data).hexdigest()
            with open(os.path.join(args.artifacts, 'crash-' + digest), 'wb') as f:
                f.write(data)
            print('field_receive: %s: %s (input saved as crash-%s)' % (type(e).__name__, e, digest))
            continue
        digest = hashlib.sha1(data).hexdigest()[:16]
        if len(kept) < 200 and rng.random() < 0.01 and digest not in kept:  # a small, varied working corpus
            kept.add(digest)
            pool.append(data)
            with open(os.path.join(args.corpus, digest), 'wb') as f:
                f.write(data)
    print('field_receive: %d inputs in %.0f s, %d failures' % (runs, args.seconds, failures))
    return 1 if failures else 0


if __name__ == '__main__':
    sys.exit(main())
