"""The processes of one launched run, for the tests that start roslaunch themselves (run_lifecycle_test,
false_failures_test): roslaunch setsid's every node, so a run's processes are found by an environment marker that
the test sets on roslaunch, not by process group."""
import socket

import psutil


def free_port():
    """A TCP port that was free a moment ago (for the run's own master)."""
    with socket.socket() as s:
        s.bind(('', 0))
        return s.getsockname()[1]


def marked_processes(marker, key):
    """Live (not zombie) processes whose environment has marker=key."""
    found = []
    for process in psutil.process_iter(['status']):
        if process.info['status'] == psutil.STATUS_ZOMBIE:
            continue
        try:
            if process.environ().get(marker) == key:
                found.append(process)
        except psutil.Error:
            continue
    return found


def command_line(process):
    """The process's command line as one string; '' if it ended meanwhile."""
    try:
        return ' '.join(process.cmdline())
    except psutil.Error:
        return ''
