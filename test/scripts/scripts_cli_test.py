#!/usr/bin/python3
"""ctest scripts_cli_test: every script in scripts/ answers -h/--help with a usage text and exit 0, and refuses an
unknown option (and a missing option value) with exit 2 and an "error: ..." naming it, all without side effects.

The scripts run from a temporary copy of scripts/ and python/ (so their SWARM_COVERAGE_ROOT is the copy) with
SWARM_COVERAGE_BUILD inside the copy; after every run no file or folder of the copy may have appeared, gone or
changed. usage: scripts_cli_test.py --build BUILD_DIR (the real build folder: `coverage` and `ros` need it)."""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NOT_SCRIPTS = {"env.sh": "sourced by the scripts", "thesis_tables_online.csv": "data of plot_online.py"}
BUILD = None  # the real build folder (--build)


def snapshot(root):
    """Every file and folder under root with its size and modification time."""
    state = {}
    for folder, dirs, files in os.walk(root):
        for name in dirs + files:
            path = os.path.join(folder, name)
            info = os.lstat(path)
            state[os.path.relpath(path, root)] = (info.st_size, info.st_mtime_ns)
    return state


class ScriptsCliTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="scripts_cli_test_")
        cls.root = os.path.join(cls.tmp, "root")
        shutil.copytree(os.path.join(SOURCE, "scripts"), os.path.join(cls.root, "scripts"), symlinks=True)
        shutil.copytree(os.path.join(SOURCE, "python"), os.path.join(cls.root, "python"), symlinks=True,
                        ignore=shutil.ignore_patterns("__pycache__"))
        cls.scripts = sorted(name for name in os.listdir(os.path.join(cls.root, "scripts")) if name not in NOT_SCRIPTS)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def run_script(self, name, args, build=None):
        """Runs scripts/NAME ARGS in the copy; returns (exit code, stdout, stderr). Fails on any side effect."""
        env = dict(os.environ)
        env["SWARM_COVERAGE_BUILD"] = build or os.path.join(self.root, "build")
        before = snapshot(self.root)
        proc = subprocess.run([os.path.join(self.root, "scripts", name)] + args, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, universal_newlines=True, env=env, timeout=120,
                              cwd=self.tmp)
        after = snapshot(self.root)
        changed = sorted(p for p in set(before) | set(after) if before.get(p) != after.get(p))
        self.assertEqual(changed, [], "scripts/%s %s changed the tree" % (name, " ".join(args)))
        return proc.returncode, proc.stdout, proc.stderr

    def expect_arg_error(self, name, args, *fragments, build=None):
        code, out, err = self.run_script(name, args, build)
        self.assertEqual(code, 2, "scripts/%s %s: exit %d\nstdout: %s\nstderr: %s" % (name, " ".join(args), code,
                                                                                      out, err))
        self.assertIn("error", err, "scripts/%s %s" % (name, " ".join(args)))
        for fragment in fragments:
            self.assertIn(fragment, err, "scripts/%s %s" % (name, " ".join(args)))

    def test_every_file_is_an_executable_script_or_known_data(self):
        self.assertIn("build", self.scripts)  # the copy is the real scripts/ folder
        for name in self.scripts:
            self.assertTrue(os.access(os.path.join(self.root, "scripts", name), os.X_OK),
                            "scripts/%s is not executable (nor listed in NOT_SCRIPTS)" % name)
        for name in NOT_SCRIPTS:
            self.assertTrue(os.path.exists(os.path.join(self.root, "scripts", name)), name)

    def test_help_prints_the_usage_and_exits_0(self):
        for name in self.scripts:
            for flag in ("-h", "--help"):
                code, out, err = self.run_script(name, [flag])
                self.assertEqual(code, 0, "scripts/%s %s: exit %d, stderr: %s" % (name, flag, code, err))
                self.assertIn("usage", out.lower(), "scripts/%s %s printed: %s" % (name, flag, out))

    def test_unknown_option_exits_2_naming_it(self):
        for name in self.scripts:
            # scripts/coverage hands every argument to the built binary, which names an unknown subcommand
            build = BUILD if name == "coverage" else None
            self.expect_arg_error(name, ["--no-such-option"], "--no-such-option", build=build)

    def test_unknown_option_after_valid_ones_exits_2(self):
        self.expect_arg_error("build", ["--no-deps", "--no-such-option"], "--no-such-option")
        self.expect_arg_error("test", ["--no-workspace-build"], "--no-workspace-build")  # a typo of the option
        self.expect_arg_error("experiments-online", ["--skip-build", "--no-such-option"], "--no-such-option")
        self.expect_arg_error("ros", ["--own-master", "--no-such-option", "true"], "--no-such-option")
        self.expect_arg_error("bench-offline", ["a", "no-such-step"], "no-such-step")

    def test_missing_option_value_exits_2_naming_it(self):
        for option in ("--samples", "--seed", "--jitter", "--algorithms", "--max-steps", "--lambda", "--maps-samples",
                       "--maps", "--city-samples", "--city-maps"):
            self.expect_arg_error("experiments-online", [option], option)
            self.expect_arg_error("experiments-online", [option, "--skip-build"], option)
        self.expect_arg_error("bench_ortools.py", ["--map"], "--map")
        self.expect_arg_error("cover_feasibility_cpsat.py", ["--length"], "--length")
        self.expect_arg_error("plot_online.py", ["--data"], "--data")

    def test_bad_operands_exit_2(self):
        self.expect_arg_error("generate-maps", ["a", "b"], "more than one OUT_DIR")
        self.expect_arg_error("demo", ["a", "b"], "more than one MAP")
        self.expect_arg_error("demo", [os.path.join(self.tmp, "no_such_map.txt")], "no_such_map.txt")
        self.expect_arg_error("fuzz", ["10", "no_such_fuzzer"], "no_such_fuzzer")
        self.expect_arg_error("fuzz", ["0"], "SECONDS")
        self.expect_arg_error("ros", [], "COMMAND")
        self.expect_arg_error("install-deps", ["extra"], "extra")
        missing_map = os.path.join(self.tmp, "no_such_map.txt")
        self.expect_arg_error("cover_feasibility_cpsat.py", ["--map", missing_map, "--starts", "1", "--length", "4"],
                              "no_such_map.txt")
        self.expect_arg_error("cover_feasibility_cpsat.py", ["--map", missing_map, "--length", "4"], "--starts",
                              "--plan")
        self.expect_arg_error("cover_feasibility_cpsat.py",
                              ["--map", missing_map, "--starts", "1", "--length", "-2"], "--length")
        self.expect_arg_error("check-workspace-builds", ["extra"], "extra")
        self.expect_arg_error("bench-swarm", ["--robots", "0"], "--robots")
        self.expect_arg_error("bench-swarm", ["--sims", "kinematic,gazebo"], "--sims", "gazebo")
        self.expect_arg_error("bench-swarm", ["--map", os.path.join(self.tmp, "no_such_map.txt")], "no_such_map.txt")
        self.expect_arg_error("bench-swarm", ["--timeout", "0"], "--timeout")
        self.expect_arg_error("bench-swarm", ["--launch-arg", "swarm_poses"], "--launch-arg", "NAME:=VALUE")

    def test_bench_swarm_dry_run_prints_one_launch_per_row(self):
        # the rows' scenarios go through launch_run.launch_command, the batch runner's: a key it needs and the
        # row lacks (its "fault") broke every row once
        code, out, err = self.run_script("bench-swarm", ["--dry-run", "--robots", "6,20", "--map", os.path.join(SOURCE, "maps", "free_40x40.txt")],
                                         build=BUILD)
        self.assertEqual(code, 0, err)
        lines = out.splitlines()
        self.assertEqual(len(lines), 8, out)  # 2 sims x 2 modes x 2 swarm sizes
        for sim in ("kinematic", "bullet"):
            for launch in ("online.launch", "offline.launch"):
                for robots in (6, 20):
                    row = [line for line in lines if launch in line and " sim:=%s " % sim in line
                           and " robots:=%d " % robots in line]
                    self.assertEqual(len(row), 1, out)
                    self.assertTrue(row[0].startswith("roslaunch -p "), row[0])
                    self.assertNotIn("nodelets:=false", row[0])  # no fault: the default (nodelet) layout

    def test_experiments_online_refuses_the_options_it_sets(self):
        # its two runs set these themselves: forwarding them collided in the second run after the first had
        # rewritten docs/data/online
        for option in ("--out-dir", "--sets", "--async-jitter", "--heatmap-steps"):
            self.expect_arg_error("experiments-online", [option, "1"], option)
        self.expect_arg_error("experiments-online", ["--jitter", "1"], "--jitter")
        self.expect_arg_error("experiments-online", ["--samples", "many"], "--samples")
        self.expect_arg_error("experiments-online", ["--maps-samples", "many"], "--maps-samples")
        self.expect_arg_error("experiments-online", ["--only-maps", "--skip-maps"], "--only-maps")

    def test_ros_gives_the_command_its_own_arguments(self):
        # setup.bash must not see the arguments (catkin's _setup_util.py used to take them as its own)
        code, out, err = self.run_script("ros", ["rosrun", "swarm_coverage", "coverage", "plan", "--help"],
                                         build=BUILD)
        self.assertEqual(code, 0, err)
        self.assertIn("usage: coverage plan", out)
        self.assertNotIn("command not found", err)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True, help="the build folder (with devel/lib/swarm_coverage/coverage)")
    args, rest = parser.parse_known_args()
    BUILD = os.path.abspath(args.build)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
