"""One launch run of a batch, isolated: its own ROS master on a free port, its own ROS_HOME, a wall-clock timeout
and a memory cap on all its processes together, and a results row made from its report.

`run_scenario` is what a Dask worker executes (one at a time per single-threaded worker). Dask has no task
timeout and a worker's death does not kill its subprocesses, so this module ends the run's processes itself; it
finds them by a marker in their environment, by which the runner also ends the runs a killed batch left over."""
import json
import os
import signal
import socket
import subprocess
import sys
import time

import psutil

# the marker every process of a run carries in its environment: how the run's processes are found
RUN_MARKER = "SWARM_COVERAGE_BATCH_RUN"
POLL_S = 0.25  # how often the run is checked for its end, its timeout and its memory [s wall]
GRACE_S = 10.0  # after SIGINT, how long roslaunch may take to shut its nodes down before SIGKILL [s wall]
# what --record keeps of a run: the count, pose and target topics and the offline network's messages
RECORD_TOPICS = r"/updateLRTACount|/quad_[0-9]+/(pose|target)|/quadCtrlSignal|/pathCompleted"


def free_port():
    """A TCP port that is free on loopback now (the master binds it a moment later)."""
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def spread_starts(coverage, map_path, robots):
    """`robots` well-spread start vertices (farthest-point sampling, `coverage plan --spread-starts`), as
    the launch files' comma list."""
    plan_path = "%s.spread-%d-%d.json" % (map_path.replace("/", "_"), robots, os.getpid())
    plan_path = os.path.join("/tmp", plan_path[-200:])
    try:
        subprocess.run([coverage, "plan", "--map", map_path, "--robots", str(robots), "--spread-starts",
                        "--allow-unreachable", "--algorithm", "partition", "--time-limit", "0.05",
                        "--out", plan_path], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                       universal_newlines=True)
        with open(plan_path, encoding="utf-8") as stream:
            return ",".join(str(robot["start"]) for robot in json.load(stream)["robots"])
    finally:
        if os.path.exists(plan_path):
            os.remove(plan_path)


def launch_command(scenario, port, report, starts):
    """The roslaunch command line of a scenario (online.launch or offline.launch, headless, on sim time)."""
    online = scenario["mode"] == "online"
    args = {
        "map": scenario["map"], "robots": scenario["robots"], "min_visits": scenario["min_visits"],
        "starts": starts, "sim": scenario["sim"], "report": report, "allow_unreachable": "true",
        "algorithm": scenario["algorithm"] if online else scenario["planner"],
    }
    if online:
        args["seed"] = scenario["seed"]
        if "loss" in scenario["fault"]:
            args["drop_probability"] = scenario["fault"]["loss"]
    if "kill_robot" in scenario["fault"]:
        args["nodelets"] = "false"  # the fault injector kills one robot's process (fault_command)
    args.update(scenario["launch_args"])
    return ["roslaunch", "-p", str(port), "swarm_coverage", "online.launch" if online else "offline.launch"] + [
        "%s:=%s" % (name, value) for name, value in args.items()]


def fault_command(scenario, injector):
    """The fault injector's command line for a scenario with a robot failure, else None."""
    fault = scenario["fault"]
    if "kill_robot" not in fault:
        return None
    node = "/quad_%d_%s" % (fault["kill_robot"], "coverage" if scenario["mode"] == "online" else "offline")
    return [sys.executable, injector, "--node", node, "--at", repr(fault["at_s"])]


class RunProcesses:
    """The live processes of one run: every process whose environment carries the run's marker. Process groups
    cannot hold a run together: roslaunch starts each node in a session of its own (os.setsid), and a node whose
    roslaunch was killed is re-parented to init, but every one of them inherits the marker."""

    def __init__(self, key):
        self.key = key
        self.known = {}  # (pid, start time) -> whether it is the run's (negatives only once settled)

    def members(self):
        now = time.time()
        live = []
        for process in psutil.process_iter(["create_time", "status"]):
            if process.info["status"] == psutil.STATUS_ZOMBIE:
                continue
            ident = (process.pid, process.info["create_time"])
            belongs = self.known.get(ident)
            if belongs is None:
                try:
                    belongs = process.environ().get(RUN_MARKER) == self.key
                except psutil.Error:
                    continue
                # a process forked a moment ago may not have exec'd with the run's environment yet
                if belongs or now - process.info["create_time"] > 1.0:
                    self.known[ident] = belongs
            if belongs:
                live.append(process)
        return live

    def rss_bytes(self):
        total = 0
        for process in self.members():
            try:
                total += process.memory_info().rss
            except psutil.Error:
                continue
        return total

    def end(self, grace_s=GRACE_S):
        """SIGINT to every process of the run (roslaunch shuts its nodes down, rosbag closes its bag), then
        SIGKILL to whatever is left after grace_s. Returns the number of processes that had to be killed."""
        return end_processes(self.members, grace_s)


def end_processes(members, grace_s):
    """SIGINT to the processes members() lists, SIGKILL to those still there after grace_s; returns how many
    had to be killed."""
    for process in members():
        try:
            process.send_signal(signal.SIGINT)
        except psutil.Error:
            pass
    deadline = time.monotonic() + grace_s
    while time.monotonic() < deadline and members():
        time.sleep(POLL_S)
    left = members()
    for process in left:
        try:
            process.kill()
        except psutil.Error:
            pass
    return len(left)


def still_running(processes):
    """Those of processes that are alive (not ended, not zombies)."""
    alive = []
    for process in processes:
        try:
            if process.is_running() and process.status() != psutil.STATUS_ZOMBIE:
                alive.append(process)
        except psutil.Error:
            continue
    return alive


def processes_by_run(keys):
    """One scan of the machine: the live processes of each of these run keys (those a killed batch left)."""
    keys = set(keys)
    found = {}
    for process in psutil.process_iter(["status"]):
        if process.info["status"] == psutil.STATUS_ZOMBIE:
            continue
        try:
            key = process.environ().get(RUN_MARKER)
        except psutil.Error:
            continue
        if key in keys:
            found.setdefault(key, []).append(process)
    return found


def flatten_report(report):
    """The report's figures as flat columns: every metric, the coverage and its completion time, the robots'
    distance flown and (Bullet) rotor energy summed and max, the simulator's figures (sim_*), the end reason and
    the number of failures, and with message loss the dropped updates (total, and per robot)."""
    row = {}
    for name, value in report.get("metrics", {}).items():
        row[name] = value
    coverage = report.get("coverage", {})
    row["complete"] = coverage.get("complete")
    row["completion_time_s"] = coverage.get("completion_time_s")
    # the physical measures of every robot (distance flown from the poses; Bullet: rotor energy), summed and max
    for field, column in (("distance_m", "distance_m"), ("energy_j", "energy_j")):
        values = [robot[field] for robot in report.get("robots", []) if field in robot]
        if values:
            row[column + "_total"] = sum(values)
            row[column + "_max"] = max(values)
    for name, value in report.get("sim", {}).items():
        row["sim_" + name] = value
    for name in ("ended_by", "runtime_s", "unreachable_cells", "rejected_updates", "duplicate_updates"):
        if name in report:
            row[name] = report[name]
    if "dropped_updates" in report:  # the message-loss fault: updates of other robots each robot dropped
        dropped = report["dropped_updates"]
        row["dropped_updates"] = sum(n for n in dropped if n >= 0)
        row["dropped_updates_per_robot"] = " ".join(str(n) for n in dropped)
    row["failures"] = len(report.get("failures", []))
    row["free_cells"] = report.get("map", {}).get("free_cells")
    return row


def record_command(bag_path):
    """rosbag record of RECORD_TOPICS into bag_path (closed properly on SIGINT)."""
    return ["rosbag", "record", "--quiet", "-O", bag_path, "--regex", RECORD_TOPICS]


def run_scenario(key, scenario, run_dir, timeout_s, memory_mb, coverage, injector, record=False):
    """Runs one scenario in run_dir and returns its results row (never raises for a failed run: a crash, a hang
    or a memory overrun is a status). status: ok (report complete), incomplete (report says not complete),
    failed (no report), timeout, memory_limit, error (the run could not be started). With record, the run's
    topics go to RUN_DIR/run.bag (row field `bag`)."""
    os.makedirs(run_dir, exist_ok=True)
    report_path = os.path.join(run_dir, "report.json")
    log_path = os.path.join(run_dir, "launch.log")
    if os.path.exists(report_path):
        os.remove(report_path)
    row = {"key": key, "status": "error", "log": log_path, "report": report_path, "run_dir": run_dir,
           "started_at": round(time.time(), 3)}
    started = time.monotonic()
    try:
        starts = {"first": ""}.get(scenario["starts"], scenario["starts"])
        if starts == "spread":
            starts = spread_starts(coverage, scenario["map"], scenario["robots"])
        row["starts_used"] = starts
        port = free_port()
        env = dict(os.environ)
        env.update({"ROS_MASTER_URI": "http://127.0.0.1:%d" % port, "ROS_HOSTNAME": "127.0.0.1",
                    "ROS_HOME": os.path.join(run_dir, "ros_home"), RUN_MARKER: key})
        env["ROS_LOG_DIR"] = os.path.join(env["ROS_HOME"], "log")
        env.pop("ROS_IP", None)
        os.makedirs(env["ROS_LOG_DIR"], exist_ok=True)
        command = launch_command(scenario, port, report_path, starts)
        with open(log_path, "w", encoding="utf-8") as log:
            log.write("$ %s\n" % " ".join(command))
            log.flush()
            launch = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                      env=env, cwd=run_dir, start_new_session=True)
            run = RunProcesses(key)
            helpers = [fault_command(scenario, injector)]
            if record:
                row["bag"] = os.path.join(run_dir, "run.bag")
                helpers.append(record_command(row["bag"]))
            helper_processes = [subprocess.Popen(helper, stdout=log, stderr=subprocess.STDOUT,
                                                 stdin=subprocess.DEVNULL, env=env, cwd=run_dir,
                                                 start_new_session=True) for helper in helpers if helper]
            row.update(watch(launch, run, timeout_s, memory_mb * 1024 * 1024))
            # the run's own nodes are gone once roslaunch has ended; the fault injector and rosbag get SIGINT
            # (rosbag then closes the bag) and whatever is still there after the grace time is killed
            row["killed_leftovers"] = run.end(grace_s=GRACE_S if record or row["status"] == "timeout" else 2.0)
            for process in helper_processes:  # reaped, so a long-lived worker collects no zombies
                process.wait()
    except (OSError, subprocess.CalledProcessError) as error:
        row["status"] = "error"
        row["error"] = str(error) + (": " + error.stderr.strip() if getattr(error, "stderr", None) else "")
    row["wall_time_s"] = round(time.monotonic() - started, 3)
    row["ended_at"] = round(time.time(), 3)
    if row["status"] in ("finished", "failed") and os.path.isfile(report_path):
        try:
            with open(report_path, encoding="utf-8") as stream:
                report = json.load(stream)
            row.update(flatten_report(report))
            row["status"] = "ok" if row.get("complete") else "incomplete"
        except (OSError, ValueError) as error:
            row["status"] = "failed"
            row["error"] = "unreadable report: %s" % error
    elif row["status"] == "finished":
        row["status"] = "failed"
        row["error"] = "roslaunch ended without a report (see the log)"
    return row


def watch(launch, run, timeout_s, memory_bytes):
    """Waits for roslaunch to end, ending the whole run at the timeout or when the run's resident memory
    exceeds memory_bytes. Returns status (finished, timeout or memory_limit), exit code and peak memory."""
    deadline = time.monotonic() + timeout_s
    peak = 0
    status = "finished"
    while launch.poll() is None:
        rss = run.rss_bytes()
        peak = max(peak, rss)
        if rss > memory_bytes:
            status = "memory_limit"
            break
        if time.monotonic() > deadline:
            status = "timeout"
            break
        time.sleep(POLL_S)
    if status != "finished":
        run.end()
        launch.wait()
    return {"status": status, "exit_code": launch.returncode, "peak_rss_mb": round(peak / 1048576.0, 1)}
