#!/usr/bin/python3
"""Unit tests of the emulated link's fault injection (issue 12): seeded loss, duplication and reordering rates
within statistical bounds, delays, and the cut from time T."""
import unittest

from swarm_coverage_field.link_faults import FaultyChannel, LinkFaults


def send(channel, count, start=0.0, step=0.01):
    out = []
    for k in range(count):
        now = start + k * step
        channel.offer(b'%d' % k, now)
        out.extend(channel.due(now))
    out.extend(channel.due(start + count * step + 100.0))
    return out


class LinkFaultsTest(unittest.TestCase):
    def test_clean_link_passes_everything_in_order(self):
        out = send(FaultyChannel(LinkFaults()), 100)
        self.assertEqual(out, [b'%d' % k for k in range(100)])

    def test_loss_rate(self):
        channel = FaultyChannel(LinkFaults(loss=0.2, seed=7))
        out = send(channel, 10000)
        self.assertAlmostEqual(channel.counts['lost'] / 10000.0, 0.2, delta=0.015)  # 4 sigma
        self.assertEqual(len(out), 10000 - channel.counts['lost'])

    def test_duplicates_and_reordering(self):
        channel = FaultyChannel(LinkFaults(duplicate=0.05, reorder=0.05, seed=9))
        out = send(channel, 10000)
        self.assertAlmostEqual(channel.counts['duplicated'] / 10000.0, 0.05, delta=0.01)
        self.assertGreater(channel.counts['reordered'], 300)
        self.assertEqual(len(out), 10000 + channel.counts['duplicated'] - (1 if channel._held else 0))
        swaps = sum(1 for a, b in zip(out, out[1:]) if int(a) > int(b))
        self.assertGreater(swaps, 300)

    def test_same_seed_same_faults(self):
        a = send(FaultyChannel(LinkFaults(loss=0.3, duplicate=0.1, reorder=0.1, seed=4)), 500)
        b = send(FaultyChannel(LinkFaults(loss=0.3, duplicate=0.1, reorder=0.1, seed=4)), 500)
        c = send(FaultyChannel(LinkFaults(loss=0.3, duplicate=0.1, reorder=0.1, seed=5)), 500)
        self.assertEqual(a, b)
        self.assertNotEqual(a, c)

    def test_delay(self):
        channel = FaultyChannel(LinkFaults(delay=0.5))
        channel.offer(b'x', 1.0)
        self.assertEqual(channel.due(1.49), [])
        self.assertEqual(channel.due(1.5), [b'x'])

    def test_cut_counts_from_arming(self):
        channel = FaultyChannel(LinkFaults(cut_at=2.0, cut_for=1.0))
        channel.offer(b'a', 5.0)
        self.assertEqual(channel.due(5.0), [b'a'])  # not armed yet: no cut
        channel.cut_origin = 10.0
        for t, passes in [(11.9, True), (12.0, False), (12.9, False), (13.0, True)]:
            channel.offer(b't', t)
            self.assertEqual(channel.due(t), [b't'] if passes else [], t)
        self.assertEqual(channel.counts['cut'], 2)

    def test_bad_parameters(self):
        for kwargs in [{'loss': 1.5}, {'duplicate': -0.1}, {'delay': -1.0}, {'cut_at': -2.0}, {'cut_for': 0.0}]:
            with self.assertRaises(ValueError):
                LinkFaults(**kwargs)


if __name__ == '__main__':
    unittest.main()
