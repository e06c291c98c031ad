"""Scaffolding shared by the rostest checkers of malformed node parameters (param_errors_checker.py,
offline_param_errors_checker.py, bullet_param_checker.py): find a node executable, run it once under a fresh
node name, and check that it refused its parameters cleanly."""
import itertools
import subprocess

import roslib.packages

PKG = 'swarm_coverage'
EXIT_BAD_PARAMETER = 2  # kExitBadParameter of include/swarm_coverage/ros/node_params.h

_runs = itertools.count(1)


def executable(name):
    """Path of node executable `name` of the package; RuntimeError when it is not built."""
    found = roslib.packages.find_node(PKG, name)
    if not found:
        raise RuntimeError('executable %s of %s not found (is the package built?)' % (name, PKG))
    return found[0]


def fresh_node_name(prefix):
    """A '__name:=<prefix>_<n>' remapping never used before in this process: private params never leak between
    runs."""
    return '__name:=%s_%d' % (prefix, next(_runs))


def run_node(node, args, prefix, timeout=30):
    """Runs node executable `node` with `args` under a fresh name; the finished subprocess.CompletedProcess
    (text stdout and stderr)."""
    return subprocess.run([executable(node)] + args + [fresh_node_name(prefix)], stdout=subprocess.PIPE,
                          stderr=subprocess.PIPE, timeout=timeout, universal_newlines=True)


def assert_bad_parameter_exit(test, code, output, fragments, fatal=True):
    """The run exited with EXIT_BAD_PARAMETER and its `output` contains every fragment (and 'FATAL' when
    `fatal`: the message was a ROS_FATAL)."""
    test.assertEqual(code, EXIT_BAD_PARAMETER, 'exit code %d, output: %s' % (code, output))
    if fatal:
        test.assertIn('FATAL', output)
    for fragment in fragments:
        test.assertIn(fragment, output)
