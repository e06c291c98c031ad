#!/usr/bin/python3
"""ctest batch_runner_test: scripts/batch (python/swarm_coverage_batch) end to end, through the real launch files and nodes.

- bad experiment files exit 2 naming the key, and nothing runs or is written;
- the grid, the scenario keys, the results store and the progress line, without ROS;
- two runs in parallel on a Dask LocalCluster of 2 workers see only their own topics: every count update
  recorded in one run's bag is a move of that run's own report, and not of the other's;
- a run that outlives its timeout is killed as a whole and recorded as `timeout` with its log, and the batch goes on;
- a batch whose runner is killed (SIGKILL) resumes with the same command and runs nothing twice.
After each ROS case no process of the batch remains. usage: batch_runner_test.py --build BUILD_DIR"""
import argparse
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import psutil

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "python"))
from swarm_coverage_batch import experiment  # noqa: E402
from swarm_coverage_batch.launch_run import RUN_MARKER  # noqa: E402
from swarm_coverage_batch.progress import Progress  # noqa: E402
from swarm_coverage_batch.results import ResultStore  # noqa: E402

BUILD = None  # the build folder (--build)
MAP_A = os.path.join(SOURCE, "maps", "omega2_6x6.txt")  # 27 free cells of 36: ids up to 35
MAP_B = os.path.join(SOURCE, "maps", "free_10x10.txt")  # ids up to 99


def leftover_processes(keys):
    """Processes still carrying the batch marker of one of these run keys."""
    left = []
    for process in psutil.process_iter(["pid"]):
        try:
            if process.environ().get(RUN_MARKER) in keys:
                left.append("%d %s" % (process.pid, " ".join(process.cmdline())[:120]))
        except psutil.Error:
            continue
    return left


class BatchCase(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="batch_runner_test_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def write_experiment(self, text, name="exp.yaml"):
        path = os.path.join(self.tmp, name)
        with open(path, "w", encoding="utf-8") as stream:
            stream.write(text)
        return path

    def batch(self, *args, timeout=600):
        env = dict(os.environ, SWARM_COVERAGE_BUILD=BUILD)
        return subprocess.run([os.path.join(SOURCE, "scripts", "batch")] + list(args), stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, universal_newlines=True, env=env, timeout=timeout)

    def rows(self, out):
        with open(os.path.join(out, "results.jsonl"), encoding="utf-8") as stream:
            return [json.loads(line) for line in stream if line.strip()]

    def assert_nothing_left(self, out):
        keys = {row["key"] for row in self.rows(out)}
        deadline = time.monotonic() + 15
        while leftover_processes(keys) and time.monotonic() < deadline:
            time.sleep(0.5)
        self.assertEqual(leftover_processes(keys), [])


class ExperimentFileTest(BatchCase):
    GOOD = "maps: [%s]\nmodes: [online:nc]\nrobots: [2]\nsim: kinematic\n" % MAP_A

    def expect_refused(self, text, *fragments):
        path = self.write_experiment(text)
        out = os.path.join(self.tmp, "out")
        proc = self.batch(path, "--out", out)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertIn("error: %s" % path, proc.stderr)
        for fragment in fragments:
            self.assertIn(fragment, proc.stderr)
        self.assertFalse(os.path.exists(out), "a refused experiment wrote %s" % out)

    def test_bad_files_name_the_key_and_run_nothing(self):
        self.expect_refused(self.GOOD + "robot_count: 3\n", "robot_count", "unknown key")
        self.expect_refused(self.GOOD.replace("robots: [2]", "robots: [0]"), "robots[0]", ">= 1")
        self.expect_refused(self.GOOD.replace("robots: [2]", "robots: [two]"), "robots[0]")
        self.expect_refused(self.GOOD.replace(MAP_A, "no_such_map.txt"), "maps[0]", "no_such_map.txt")
        self.expect_refused(self.GOOD.replace("online:nc", "online:dfs"), "modes[0].algorithm", "dfs")
        self.expect_refused(self.GOOD.replace("kinematic", "gazebo"), "sim[0]", "gazebo")
        self.expect_refused(self.GOOD + "faults: [{kill_robot: 0, at: 3}]\n", "faults[0].at", "unknown key")
        self.expect_refused(self.GOOD + "faults: [{kill_robot: 5, at_s: 3}]\n", "faults[0].kill_robot")
        self.expect_refused(self.GOOD + "launch_args: {robots: 4}\n", "launch_args.robots")
        self.expect_refused(self.GOOD + "timeout_s: -1\n", "timeout_s")
        self.expect_refused(self.GOOD.replace("robots: [2]\n", ""), "robots", "missing")
        self.expect_refused("maps: [a\n", "not valid YAML")
        self.expect_refused(self.GOOD + "starts: ['0,5,7']\n", "starts[0]", "3 starts")
        self.expect_refused(self.GOOD + "faults: [{loss: 1.5}]\n", "faults[0].loss", "probability")
        self.expect_refused(self.GOOD + "faults: [{loss: high}]\n", "faults[0].loss", "probability")
        self.expect_refused(self.GOOD + "faults: [{name: quiet}]\n", "faults[0]", "kill_robot and at_s, or loss")
        self.expect_refused(self.GOOD.replace("online:nc", "offline") + "faults: [{loss: 0.2}]\n", "faults[0].loss",
                            "offline")
        self.expect_refused(self.GOOD + "launch_args: {drop_probability: 0.5}\n", "launch_args.drop_probability")

    def test_unknown_option_and_no_file_exit_2(self):
        proc = self.batch("--no-such-option")
        self.assertEqual(proc.returncode, 2)
        self.assertIn("--no-such-option", proc.stderr)
        proc = self.batch()
        self.assertEqual(proc.returncode, 2)
        self.assertIn("EXPERIMENT.yaml", proc.stderr)


class GridTest(BatchCase):
    def test_the_grid_expands_in_order_with_stable_distinct_keys(self):
        path = self.write_experiment("maps: [%s, %s]\nmodes: [online:nc, {mode: offline, planner: partition}]\n"
                                     "robots: [1, 3]\nmin_visits: [1, 2]\nsim: [kinematic, bullet]\n"
                                     "repetitions: 3\nseed: 10\n" % (MAP_A, MAP_B))
        settings = experiment.load_experiment(path, SOURCE)
        runs = experiment.expand_runs(settings)
        self.assertEqual(len(runs), 2 * 2 * 2 * 2 * 2 * 3)
        self.assertEqual(len({run.key for run in runs}), len(runs))
        again = experiment.expand_runs(experiment.load_experiment(path, SOURCE))
        self.assertEqual([run.key for run in runs], [run.key for run in again])
        self.assertEqual([run.scenario["seed"] for run in runs[:3]], [10, 11, 12])
        self.assertEqual(runs[0].scenario["map"], os.path.realpath(MAP_A))
        self.assertEqual(runs[-1].scenario["planner"], "partition")

    def test_a_loss_fault_keeps_the_keys_of_the_runs_without_it(self):
        base = "maps: [%s]\nmodes: [online:nc]\nrobots: [2]\nfaults: %s\n"
        plain = experiment.expand_runs(experiment.load_experiment(self.write_experiment(
            base % (MAP_A, "[none, {kill_robot: 1, at_s: 5}]"), "a.yaml"), SOURCE))
        lossy = experiment.expand_runs(experiment.load_experiment(self.write_experiment(
            base % (MAP_A, "[none, {kill_robot: 1, at_s: 5}, {loss: 0.2}, {kill_robot: 1, at_s: 5, loss: 0.2}]"),
            "b.yaml"), SOURCE))
        self.assertEqual([run.key for run in lossy[:2]], [run.key for run in plain])
        self.assertEqual([run.scenario["fault"] for run in lossy[2:]],
                         [{"name": "loss0.2", "loss": 0.2},
                          {"name": "kill1@5s+loss0.2", "kill_robot": 1, "at_s": 5.0, "loss": 0.2}])

    def test_the_store_skips_a_line_cut_by_a_killed_runner(self):
        out = self.tmp
        with open(os.path.join(out, "results.jsonl"), "w", encoding="utf-8") as stream:
            stream.write(json.dumps({"key": "a", "status": "ok"}) + "\n")
            stream.write(json.dumps({"key": "b", "status": "timeout"}) + "\n")
            stream.write('{"key": "c", "stat')
        store = ResultStore(out)
        self.assertTrue(store.finished("a"))
        self.assertTrue(store.finished("b"))
        self.assertFalse(store.finished("b", retry_failed=True))
        self.assertFalse(store.finished("c"))

    def test_progress_counts_and_eta(self):
        now = [100.0]
        stream = io.StringIO()
        progress = Progress(10, 2, stream, clock=lambda: now[0])
        progress.running = 2
        progress.show()
        self.assertIn("2/10 done, 2 running, 0 failed (2 from before), ETA ?", stream.getvalue())
        now[0] = 130.0
        progress.done, progress.failed = 2, 1  # 3 runs in 30 s, 5 left: 50 s
        progress.show()
        self.assertIn("5/10 done, 2 running, 1 failed (2 from before), ETA 50s", stream.getvalue())


class LaunchBatchTest(BatchCase):
    def test_parallel_runs_see_only_their_own_topics(self):
        import rosbag
        # rate 2 (sim s per wall s): the runs last a few seconds, long enough for rosbag to subscribe early on
        path = self.write_experiment("name: isolation\nmaps: [%s, %s]\nmodes: [online:nc]\nrobots: [2]\n"
                                     "sim: kinematic\ntimeout_s: 240\nlaunch_args: {rate_factor: 2}\n" % (MAP_A, MAP_B))
        out = os.path.join(self.tmp, "out")
        proc = self.batch(path, "--out", out, "--workers", "2", "--record")
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        rows = self.rows(out)
        self.assertEqual(sorted(row["status"] for row in rows), ["ok", "ok"])
        # both ran at once, each with a master of its own
        (a, b) = rows
        self.assertLess(a["started_at"], b["ended_at"])
        self.assertLess(b["started_at"], a["ended_at"])
        with open(a["log"], encoding="utf-8") as log_a, open(b["log"], encoding="utf-8") as log_b:
            self.assertNotEqual(log_a.readline(), log_b.readline())  # roslaunch -p PORT: other ports

        def moves(row):
            with open(row["report"], encoding="utf-8") as stream:
                return {(r["id"], i, p[i - 1], p[i]) for r in json.load(stream)["robots"]
                        for p in [r["path"]] for i in range(1, len(p))}

        for own, other in ((a, b), (b, a)):
            bag = rosbag.Bag(own["bag"])
            updates = [(m.robot, m.seq, m.from_, m.to) for _, m, _ in bag.read_messages(topics=["/updateLRTACount"])]
            bag.close()
            self.assertGreater(len(updates), 5, own["bag"])
            self.assertEqual(set(updates) - moves(own), set(), "updates of another run in %s" % own["bag"])
            self.assertNotEqual(set(updates) - moves(other), set(), "the check cannot tell the two runs apart")
        self.assert_nothing_left(out)

    def test_a_run_past_its_timeout_is_killed_and_the_batch_goes_on(self):
        # 200 visits of every cell take far longer than 45 s of wall time (the monitor's own timeout is put out of
        # reach, so only the batch's can end that run); 1 visit takes a few seconds after the swarm's startup, which
        # is most of the wall time on a loaded machine
        path = self.write_experiment("name: timeouts\nmaps: [%s]\nmodes: [online:nc]\nrobots: [2]\n"
                                     "min_visits: [200, 1]\nsim: kinematic\ntimeout_s: 45\n"
                                     "launch_args: {timeout: 1000000}\n" % MAP_A)
        out = os.path.join(self.tmp, "out")
        started = time.monotonic()
        proc = self.batch(path, "--out", out, "--workers", "1")
        self.assertEqual(proc.returncode, 1, proc.stdout + proc.stderr)  # not every run is ok
        statuses = {row["min_visits"]: row for row in self.rows(out)}
        self.assertEqual(statuses[200]["status"], "timeout")
        self.assertEqual(statuses[1]["status"], "ok")
        self.assertTrue(statuses[1]["complete"])
        self.assertGreaterEqual(statuses[200]["wall_time_s"], 45.0)
        with open(statuses[200]["log"], encoding="utf-8") as log:
            self.assertIn("roslaunch", log.readline())
        self.assertIn("timeout", proc.stderr)
        self.assertLess(time.monotonic() - started, 300)
        self.assert_nothing_left(out)

    def test_a_batch_with_message_loss_completes_and_counts_the_drops(self):
        # 4 robots on the 27-cell map: each robot receives the others' moves, (N - 1) * sum l_i updates in all,
        # and drops each with probability 0.3 (seeded); coverage completes all the same (the monitor's counts)
        path = self.write_experiment("name: loss\nmaps: [%s]\nmodes: [online:nc]\nrobots: [4]\nsim: kinematic\n"
                                     "faults: [none, {loss: 0.3}]\ntimeout_s: 240\n" % MAP_A)
        out = os.path.join(self.tmp, "out")
        proc = self.batch(path, "--out", out, "--workers", "2")
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        rows = {row["fault"]: row for row in self.rows(out)}
        self.assertEqual(sorted(rows), ["loss0.3", "none"])
        self.assertTrue(rows["none"]["complete"] and rows["loss0.3"]["complete"])
        self.assertNotIn("dropped_updates", rows["none"])
        lossy = rows["loss0.3"]
        per_robot = [int(n) for n in lossy["dropped_updates_per_robot"].split()]
        self.assertEqual(len(per_robot), 4)
        self.assertTrue(all(n >= 0 for n in per_robot), per_robot)
        self.assertEqual(sum(per_robot), lossy["dropped_updates"])
        received = 3 * lossy["total_length"]
        self.assertGreater(received, 40)
        self.assertTrue(0.15 * received <= lossy["dropped_updates"] <= 0.45 * received,
                        "%d of about %d updates dropped at p = 0.3" % (lossy["dropped_updates"], received))
        with open(os.path.join(out, "results.csv"), encoding="utf-8") as stream:
            header = stream.readline().strip().split(",")
        self.assertIn("dropped_updates", header)
        with open(lossy["log"], encoding="utf-8") as log:
            self.assertIn("drop_probability:=0.3", log.read())
        self.assert_nothing_left(out)

    def test_a_killed_batch_resumes_without_redoing_finished_runs(self):
        path = self.write_experiment("name: resume\nmaps: [%s]\nmodes: [online:nc]\nrobots: [1, 2, 3]\n"
                                     "sim: kinematic\ntimeout_s: 240\n" % MAP_A)
        out = os.path.join(self.tmp, "out")
        env = dict(os.environ, SWARM_COVERAGE_BUILD=BUILD)
        runner = subprocess.Popen([os.path.join(SOURCE, "scripts", "batch"), path, "--out", out, "--workers", "1"],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env,
                                  start_new_session=True)
        results = os.path.join(out, "results.jsonl")
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline and not (os.path.exists(results) and os.path.getsize(results) > 0):
            time.sleep(0.2)
        os.kill(runner.pid, signal.SIGKILL)  # the runner alone: its second run is left running on its own
        runner.wait()
        first = self.rows(out)
        self.assertEqual(len(first), 1)
        proc = self.batch(path, "--out", out, "--workers", "1")
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        self.assertIn("1 finished before", proc.stderr)
        rows = self.rows(out)
        self.assertEqual(len(rows), 3)
        self.assertEqual(rows[0], first[0])  # kept as it was, not run again
        self.assertEqual(sorted(row["robots"] for row in rows), [1, 2, 3])
        self.assertTrue(all(row["status"] == "ok" for row in rows))
        with open(os.path.join(out, "results.csv"), encoding="utf-8") as stream:
            self.assertEqual(len(stream.read().strip().splitlines()), 4)
        self.assert_nothing_left(out)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True, help="the build folder (with devel/setup.bash)")
    args, rest = parser.parse_known_args()
    BUILD = os.path.abspath(args.build)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
