#!/usr/bin/python3
"""ctest update_latency_test: the join of the quad nodes' latency logs (python/swarm_coverage_batch/update_latency.py)
takes the LAST subscriber's receive time per update, leaves out updates some receiver missed, and its nearest-rank
percentiles give the hand-computed values; a malformed log is refused naming FILE:LINE, a cut last line ignored."""
import os
import shutil
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "python"))
from swarm_coverage_batch import update_latency  # noqa: E402

MS = 1000000  # ns


def write_log(folder, node, lines, tail=""):
    with open(os.path.join(folder, "quad_%d_updates.csv" % node), "w", encoding="utf-8") as stream:
        stream.write(update_latency.HEADER + "\n" + "".join(line + "\n" for line in lines) + tail)


class PercentileTest(unittest.TestCase):
    def test_nearest_rank(self):
        values = [5, 1, 4, 2, 3, 10, 9, 8, 7, 6]
        self.assertEqual(update_latency.percentile(values, 50), 5)
        self.assertEqual(update_latency.percentile(values, 99), 10)
        self.assertEqual(update_latency.percentile(values, 10), 1)
        self.assertEqual(update_latency.percentile(values, 11), 2)
        self.assertEqual(update_latency.percentile(values, 100), 10)
        self.assertEqual(update_latency.percentile([7], 50), 7)

    def test_p99_of_a_hundred_values_is_the_99th(self):
        self.assertEqual(update_latency.percentile(list(range(1, 101)), 99), 99)
        self.assertEqual(update_latency.percentile(list(range(1, 201)), 99), 198)

    def test_bad_arguments(self):
        with self.assertRaises(ValueError):
            update_latency.percentile([], 50)
        with self.assertRaises(ValueError):
            update_latency.percentile([1], 0)


class JoinTest(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.mkdtemp(prefix="update_latency_test_")

    def tearDown(self):
        shutil.rmtree(self.folder)

    def test_last_subscriber_and_partial_updates(self):
        # robot 0 publishes seq 1 at 100 ms and seq 2 at 200 ms; robot 1 publishes seq 1 at 150 ms
        write_log(self.folder, 0, ["pub,0,0,1,%d" % (100 * MS), "recv,0,0,1,%d" % (101 * MS),
                                   "recv,0,1,1,%d" % (152 * MS), "pub,0,0,2,%d" % (200 * MS),
                                   "recv,0,0,2,%d" % (203 * MS)])
        write_log(self.folder, 1, ["recv,1,0,1,%d" % (107 * MS), "pub,1,1,1,%d" % (150 * MS),
                                   "recv,1,1,1,%d" % (151 * MS)])
        events, nodes = update_latency.read_logs(self.folder)
        self.assertEqual(nodes, 2)
        joined = update_latency.join(events)
        self.assertEqual(joined[(0, 1)], (100 * MS, 107 * MS))  # the later of 101 and 107 ms
        self.assertEqual(joined[(1, 1)], (150 * MS, 152 * MS))
        self.assertEqual(joined[(0, 2)], (200 * MS, None))  # robot 1 never got it
        summary = update_latency.summarize_folder(self.folder)
        self.assertEqual(summary["updates"], 2)
        self.assertEqual(summary["partial"], 1)
        self.assertEqual(summary["nodes"], 2)
        self.assertEqual(summary["p50_ms"], 2.0)   # latencies 7 ms and 2 ms
        self.assertEqual(summary["p99_ms"], 7.0)
        self.assertEqual(summary["max_ms"], 7.0)
        self.assertEqual(summary["first_publish_ns"], 100 * MS)

    def test_percentiles_over_many_updates(self):
        # 200 updates of robot 0 with latencies 1..200 us at its only other receiver, robot 1 (own echo at +0)
        pub, recv = [], []
        for seq in range(1, 201):
            sent = seq * 10 * MS
            pub += ["pub,0,0,%d,%d" % (seq, sent), "recv,0,0,%d,%d" % (seq, sent)]
            recv.append("recv,1,0,%d,%d" % (seq, sent + seq * 1000))
        write_log(self.folder, 0, pub)
        write_log(self.folder, 1, recv)
        summary = update_latency.summarize_folder(self.folder)
        self.assertEqual(summary["updates"], 200)
        self.assertEqual(summary["partial"], 0)
        self.assertEqual(summary["p50_ms"], 0.1)    # 100 us
        self.assertEqual(summary["p99_ms"], 0.198)  # the 198th of 200
        self.assertEqual(summary["max_ms"], 0.2)

    def test_a_cut_last_line_is_ignored(self):
        write_log(self.folder, 0, ["pub,0,0,1,%d" % MS, "recv,0,0,1,%d" % (2 * MS)], tail="recv,0,0,2,12")
        self.assertEqual(update_latency.summarize_folder(self.folder)["updates"], 1)

    def test_no_updates(self):
        write_log(self.folder, 0, [])
        summary = update_latency.summarize_folder(self.folder)
        self.assertEqual((summary["updates"], summary["p50_ms"], summary["first_publish_ns"]), (0, None, None))

    def test_malformed_logs_name_file_and_line(self):
        write_log(self.folder, 3, ["pub,0,0,1,5", "sent,0,0,2,6"])
        with self.assertRaisesRegex(update_latency.LatencyLogError, r"quad_3_updates\.csv:3:"):
            update_latency.read_logs(self.folder)
        write_log(self.folder, 3, ["pub,0,0,x,5"])
        with self.assertRaisesRegex(update_latency.LatencyLogError, r"quad_3_updates\.csv:2: not integers"):
            update_latency.read_logs(self.folder)
        with open(os.path.join(self.folder, "quad_3_updates.csv"), "w", encoding="utf-8") as stream:
            stream.write("robot,seq\n")
        with self.assertRaisesRegex(update_latency.LatencyLogError, r"quad_3_updates\.csv:1: expected the header"):
            update_latency.read_logs(self.folder)


if __name__ == "__main__":
    unittest.main(verbosity=2)
