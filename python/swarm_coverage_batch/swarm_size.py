"""scripts/bench-swarm: the swarm-size table of issue 11 (docs/benchmarks.md, "Swarm-size table (issue 11)").

Every row is one headless launch run (online.launch or offline.launch), isolated as scripts/batch isolates its
runs (launch_run: its own master port and ROS_HOME, the environment marker by which all its processes are found,
a wall-clock timeout that ends them all), measured from outside:
- startup: `procs_started_s`, wall seconds from roslaunch's start to the creation of the run's last process (as
  sampled every launch_run.POLL_S); `ready_s`, to the swarm's first move: online the first count update on
  updateLRTACount (a quad's first decision waits for every robot and the monitor to subscribe), offline kernelNode's
  start (offline_ready_s: kernelNode's START, or bullet_sim's first step, both of which wait for every robot);
- completion (`complete`, `ended_by`, `sim_time_s`, `completion_time_s`) and `real_time_factor` from the report;
  `wall_time_s`, from roslaunch's start to its end;
- update latency (online): publish -> last subscriber, p50/p99 (update_latency.py, the quads' ~latency_log);
- `peak_rss_mb`: the peak of the SUM of the resident memory (RSS) of all the run's processes, sampled every POLL_S;
  RSS counts the shared libraries once per process, so `peak_pss_mb`, the peak of the summed proportional set size
  (each shared page split among the processes mapping it; sampled every PSS_EVERY-th poll), is the run's real
  footprint;
- `false_failures`: the report's `failures` (no robot is killed in these runs, so every failure is false); for a
  run that wrote no report, `failures_in_log` counts the robots its log declares failed;
- after roslaunch's end: `left_at_end` processes of the run still alive, `left_after_5s` five seconds later,
  `killed` (SIGKILLed by the cleanup) and `left_after_cleanup` (a fresh scan; 0 unless something resisted SIGKILL);
- `cpu_s`: the CPU time (user + system) of all the run's processes, as last sampled, and `cpu_by_program`, the same
  per executable (bullet_sim, quadNodeCount, roslaunch, ...);
- Bullet rows: the physics alone (sim_benchmark, same map, vehicles, physics rate and 1 m cells) just before and
  just after the run, and `ros_cost_ratio` = ROS real-time factor (bullet_sim's: sim time / wall time spent
  stepping) / physics real-time factor (mean of the two); `cpu_cost_ratio` compares sim seconds per CPU second
  (the whole run's CPU, startup included, against sim_benchmark's own), which a loaded machine disturbs less;
  `stepping_cpu_s` is the run's CPU time from `ready_s` (the swarm's first move) to the end, i.e. without the
  startup (loading N robots and their maps), and `stepping_cpu_cost_ratio` the CPU ratio with that (the sim time
  before the first move, a few seconds of take-off, is still counted on the ROS side).
"""
import csv
import datetime
import json
import os
import platform
import re
import shutil
import signal
import subprocess
import time

from swarm_coverage_batch import launch_run
from swarm_coverage_batch import update_latency

PSS_EVERY = 4  # the proportional set size (shared pages split among their users) is read every 4th poll
LINGER_S = 5.0
PHYSICS_HZ = 500  # the launch files' physics_hz
PHYSICS_SIM_S = 60.0  # sim seconds of each physics-alone run  # after roslaunch's end, how long the run's processes may take to go [s wall]
COLUMNS = ["sim", "mode", "robots", "map", "status", "complete", "ended_by", "procs_started_s", "ready_s",
           "sim_time_s", "completion_time_s", "wall_time_s", "real_time_factor", "latency_p50_ms", "latency_p99_ms",
           "latency_max_ms", "latency_updates", "latency_partial", "peak_rss_mb", "peak_pss_mb", "peak_processes", "false_failures", "failures_in_log",
           "left_at_end", "left_after_5s", "killed", "left_after_cleanup", "cpu_s", "cpu_by_program", "physics_rtf", "ros_cost_ratio",
           "physics_rtf_before", "physics_rtf_after", "cpu_rtf", "physics_cpu_rtf", "cpu_cost_ratio",
           "stepping_cpu_s", "stepping_cpu_cost_ratio",
           "physics_command",
           "collisions", "max_length", "exit_code", "started_at", "date_utc", "load_avg_1m", "cpu", "rerun", "command", "error"]


def row_name(sim, mode, robots):
    return "%s-%s-%d" % (sim, mode, robots)


def rerun_command(sim, mode, robots, map_arg, sim_timeout=600.0, algorithm="nc", launch_args=None):
    """The bench-swarm command that measures this one row again."""
    extra = "" if map_arg is None else " --map %s" % map_arg
    for name, value in sorted((launch_args or {}).items()):
        extra += " --launch-arg %s:=%s" % (name, value)
    if float(sim_timeout) != 600.0:
        extra += " --sim-timeout %g" % float(sim_timeout)
    if mode == "online" and algorithm != "nc":
        extra += " --algorithm %s" % algorithm
    return "scripts/bench-swarm --sims %s --modes %s --robots %d%s" % (sim, mode, robots, extra)


def cpu_model():
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as stream:
            for line in stream:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def physics_alone(sim_benchmark, map_path, vehicles, sim_time_s, physics_hz):
    """sim_benchmark's (wall real-time factor, CPU real-time factor, command) for the same vehicles, map, physics
    rate and 1 m cells as the launch files' Bullet runs; the factors are None when it failed."""
    command = [sim_benchmark, "--map", map_path, "--vehicles", str(vehicles), "--sim-time", "%.1f" % sim_time_s,
               "--cell-size", "1", "--rate", str(physics_hz)]
    text_command = " ".join([os.path.relpath(command[0])] + command[1:])
    try:
        out = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True,
                             timeout=1800, check=True).stdout
    except (OSError, subprocess.SubprocessError):
        return None, None, text_command
    wall = re.search(r"\breal_time_factor ([0-9.]+)", out)
    cpu = re.search(r"\bcpu_real_time_factor ([0-9.]+)", out)
    if not wall or not cpu:
        return None, None, text_command
    return float(wall.group(1)), float(cpu.group(1)), text_command


def row_scenario(settings, sim, mode, robots, latency_dir=None):
    """One row's run in the scenario form of launch_run (the batch runner's): no fault, seed 0, the launch
    files' timeout set to --sim-timeout, and the quads' latency logs in latency_dir (online, when given)."""
    scenario = {"mode": mode, "map": settings["map"], "robots": robots, "min_visits": 1, "sim": sim,
                "algorithm": settings["algorithm"], "planner": settings["planner"], "seed": 0,
                "fault": {"name": "none"},
                "launch_args": {"timeout" if mode == "online" else "run_timeout": settings["sim_timeout"]}}
    scenario["launch_args"].update(settings.get("launch_args", {}))  # --launch-arg NAME:=VALUE
    if mode == "online" and latency_dir:
        scenario["launch_args"]["latency_log_dir"] = latency_dir
    return scenario


def run_row(settings, sim, mode, robots):
    """Runs one row in settings["runs_dir"]/NAME (emptied first); returns its dict (COLUMNS)."""
    name = row_name(sim, mode, robots)
    run_dir = os.path.join(settings["runs_dir"], name)
    latency_dir = os.path.join(run_dir, "latency")
    if os.path.isdir(run_dir):
        shutil.rmtree(run_dir)
    os.makedirs(latency_dir)
    report_path = os.path.join(run_dir, "report.json")
    key = "bench-swarm-%s-%d-%d" % (name, os.getpid(), int(time.time()))
    scenario = row_scenario(settings, sim, mode, robots, latency_dir)
    before = (None, None, None)
    if sim == "bullet" and settings["physics"]:
        before = physics_alone(settings["sim_benchmark"], settings["map"], robots, PHYSICS_SIM_S, PHYSICS_HZ)
    port = launch_run.free_port()
    command = launch_run.launch_command(scenario, port, report_path, "")
    row = {"sim": sim, "mode": mode, "robots": robots, "map": settings["map_arg"], "status": "error",
           "date_utc": datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M"), "load_avg_1m": os.getloadavg()[0],
           "cpu": cpu_model(), "rerun": rerun_command(sim, mode, robots, settings["map_option"], settings["sim_timeout"],
                                    settings["algorithm"], settings.get("launch_args")),
           "command": " ".join(command)}
    env = dict(settings["ros_env"])
    env.update({"ROS_MASTER_URI": "http://127.0.0.1:%d" % port, "ROS_HOSTNAME": "127.0.0.1",
                "ROS_HOME": os.path.join(run_dir, "ros_home"), launch_run.RUN_MARKER: key})
    env["ROS_LOG_DIR"] = os.path.join(env["ROS_HOME"], "log")
    env.pop("ROS_IP", None)
    os.makedirs(env["ROS_LOG_DIR"])
    log_path = os.path.join(run_dir, "launch.log")
    started_wall = time.time()
    row["started_at"] = round(started_wall, 3)
    started = time.monotonic()
    run = launch_run.RunProcesses(key)
    with open(log_path, "w", encoding="utf-8") as log:
        log.write("$ %s\n" % row["command"])
        log.flush()
        launch = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                                  cwd=run_dir, start_new_session=True)
        watched = watch_counting(launch, run, settings["wall_timeout"], settings["memory_mb"] * 1048576)
    row["wall_time_s"] = round(time.monotonic() - started, 2)
    cpu_trace = watched.pop("cpu_trace")
    row.update(watched)
    row.update(cleanup(run, launch))
    created = [created_at for (_, created_at), belongs in run.known.items() if belongs]
    if created:
        row["procs_started_s"] = round(max(created) - started_wall, 2)
    report = read_report(report_path)
    if report is not None:
        row.update(report_columns(report, report_path, started_wall, mode))
    else:
        row["failures_in_log"] = failures_in_log(log_path)
        if row["status"] == "finished":
            row["status"] = "failed"
            row["error"] = "no report (see %s)" % log_path
    if mode == "online":
        try:
            summary = update_latency.summarize_folder(latency_dir)
        except (OSError, update_latency.LatencyLogError) as error:
            row["error"] = "latency logs: %s" % error
        else:
            for field in ("p50_ms", "p99_ms", "max_ms"):
                row["latency_" + field] = summary[field]
            row["latency_updates"] = summary["updates"]
            row["latency_partial"] = summary["partial"]
            if summary["first_publish_ns"] is not None:
                row["ready_s"] = round(summary["first_publish_ns"] / 1e9 - started_wall, 2)
    if row.get("ready_s") is not None and row.get("cpu_s"):
        at_ready = [cpu for wall, cpu in cpu_trace if wall <= started_wall + float(row["ready_s"])]
        row["stepping_cpu_s"] = round(float(row["cpu_s"]) - (at_ready[-1] if at_ready else 0.0), 2)
    if sim == "bullet" and settings["physics"]:
        after = physics_alone(settings["sim_benchmark"], settings["map"], robots, PHYSICS_SIM_S, PHYSICS_HZ)
        row.update(physics_columns(before, after, row))
    return row


def physics_columns(before, after, row):
    """The physics-alone figures measured just before and just after the ROS run (the mean of the two is the
    reference, so that a load that changes during the run weighs on both sides alike) and the ratios."""
    columns = {"physics_command": before[2] or after[2]}
    measured = [m for m in (before, after) if m[0]]
    if not measured:
        return columns
    columns["physics_rtf_before"], columns["physics_rtf_after"] = before[0], after[0]
    physics = sum(m[0] for m in measured) / len(measured)
    physics_cpu = sum(m[1] for m in measured) / len(measured)
    columns["physics_rtf"] = round(physics, 2)
    columns["physics_cpu_rtf"] = round(physics_cpu, 2)
    if row.get("real_time_factor"):
        columns["ros_cost_ratio"] = round(float(row["real_time_factor"]) / physics, 3)
    if row.get("cpu_s") and row.get("sim_time_s"):
        columns["cpu_rtf"] = round(float(row["sim_time_s"]) / float(row["cpu_s"]), 2)
        columns["cpu_cost_ratio"] = round(columns["cpu_rtf"] / physics_cpu, 3)
    if row.get("stepping_cpu_s") and row.get("sim_time_s"):
        stepping_rtf = float(row["sim_time_s"]) / float(row["stepping_cpu_s"])
        columns["stepping_cpu_cost_ratio"] = round(stepping_rtf / physics_cpu, 3)
    return columns


def watch_counting(launch, run, timeout_s, memory_bytes):
    """launch_run.watch's loop, also counting the run's processes: waits for roslaunch to end, ends the whole run
    at the timeout or when its summed PSS exceeds memory_bytes. Returns status, exit code, peaks."""
    deadline = time.monotonic() + timeout_s
    peak_rss = 0
    peak_count = 0
    peak_pss = 0
    polls = 0
    cpu = {}  # pid -> its last seen CPU time [s]
    cpu_trace = []  # (wall time [s], summed CPU time of the run's processes [s]) per poll
    programs = {}  # pid -> program name
    last_pss = 0
    status = "finished"
    while launch.poll() is None:
        members = run.members()
        peak_count = max(peak_count, len(members))
        rss = 0
        pss = 0
        for process in members:
            try:
                times = process.cpu_times()
                cpu[process.pid] = times.user + times.system
                if process.pid not in programs:
                    programs[process.pid] = program_name(process)
                rss += process.memory_info().rss
                if polls % PSS_EVERY == 0:
                    pss += process.memory_full_info().pss
            except launch_run.psutil.Error:
                continue
        cpu_trace.append((time.time(), sum(cpu.values())))
        if polls % PSS_EVERY == 0:
            last_pss = pss
        polls += 1
        peak_rss = max(peak_rss, rss)
        peak_pss = max(peak_pss, pss)
        if last_pss > memory_bytes:
            status = "memory_limit"
            break
        if time.monotonic() > deadline:
            status = "timeout"
            break
        time.sleep(launch_run.POLL_S)
    if status != "finished":
        try:
            os.killpg(launch.pid, signal.SIGINT)  # roslaunch's own group first, then every marked process
        except OSError:
            pass
        run.end()
        launch.wait()
    return {"status": status, "exit_code": launch.returncode, "peak_rss_mb": round(peak_rss / 1048576.0, 1),
            "peak_pss_mb": round(peak_pss / 1048576.0, 1), "peak_processes": peak_count,
            "cpu_s": round(sum(cpu.values()), 1), "cpu_by_program": cpu_by_program(cpu, programs),
            "cpu_trace": cpu_trace}


def program_name(process):
    """The node executable or the ROS tool a process runs (roslaunch, rosmaster, rosout, ...)."""
    try:
        words = process.cmdline()
    except launch_run.psutil.Error:
        return "?"
    for word in words[:3]:
        base = os.path.basename(word)
        if base and not base.startswith("python"):
            return base
    return os.path.basename(words[0]) if words else "?"


def cpu_by_program(cpu, programs):
    """`name=CPU_S` per program, the largest first, e.g. "quadNodeCount=12.1;bullet_sim=6.0"."""
    totals = {}
    for pid, seconds in cpu.items():
        totals[programs.get(pid, "?")] = totals.get(programs.get(pid, "?"), 0.0) + seconds
    return ";".join("%s=%.1f" % item for item in sorted(totals.items(), key=lambda item: -item[1]))


def cleanup(run, launch):
    """After roslaunch's end: how many of the run's processes were left, 5 s later, killed, and after it all."""
    left_at_end = len(run.members())
    deadline = time.monotonic() + LINGER_S
    while time.monotonic() < deadline and run.members():
        time.sleep(launch_run.POLL_S)
    left_after = len(run.members())
    try:
        os.killpg(launch.pid, signal.SIGKILL)
    except OSError:
        pass
    killed = run.end(grace_s=2.0) if left_after else 0
    time.sleep(launch_run.POLL_S)
    remaining = len(launch_run.RunProcesses(run.key).members())
    return {"left_at_end": left_at_end, "left_after_5s": left_after, "killed": killed,
            "left_after_cleanup": remaining}


def failures_in_log(log_path):
    """Without a report: how many robots the run's log says were declared failed (kernelNode's and the monitor's
    "robot N failed at" lines; roslaunch prints the mission node's output to the log)."""
    failed = set()
    try:
        with open(log_path, encoding="utf-8", errors="replace") as stream:
            for line in stream:
                match = re.search(r"\brobot ([0-9]+) failed at\b", line)
                if match:
                    failed.add(int(match.group(1)))
    except OSError:
        return None
    return len(failed)


def read_report(path):
    try:
        with open(path, encoding="utf-8") as stream:
            return json.load(stream)
    except (OSError, ValueError):
        return None


def report_columns(report, report_path, started_wall, mode):
    """The row's columns taken from the run's report."""
    flat = launch_run.flatten_report(report)
    columns = {"complete": flat.get("complete"), "ended_by": flat.get("ended_by"),
               "completion_time_s": flat.get("completion_time_s"), "sim_time_s": flat.get("sim_sim_time_s"),
               "real_time_factor": round(flat["sim_real_time_factor"], 2) if flat.get("sim_real_time_factor")
               else None,
               "collisions": flat.get("sim_collisions"), "max_length": flat.get("max_length"),
               "false_failures": flat.get("failures")}
    columns["status"] = "ok" if flat.get("complete") else "incomplete"
    if mode == "offline":
        columns["ready_s"] = offline_ready_s(report, report_path, started_wall)
    return columns


def offline_ready_s(report, report_path, started_wall):
    """When the offline swarm started, seconds after roslaunch's start: the report's file time minus the wall time
    of its `sim` section, which kernelNode counts from its START (sent once every robot listens) with sim:=kinematic
    and bullet_sim from its first step (taken once every robot is connected) with sim:=bullet."""
    wall = report.get("sim", {}).get("wall_time_s")
    if not wall:
        return None
    return round(os.path.getmtime(report_path) - float(wall) - started_wall, 2)


def write_outputs(rows, out_dir, table_path):
    """docs/data/swarm/NAME.csv per row (kept across invocations), swarm_size.csv of all of them and the markdown
    table table_path."""
    for row in rows:
        write_csv(os.path.join(out_dir, row_name(row["sim"], row["mode"], int(row["robots"])) + ".csv"), [row])
    every = []
    for file_name in sorted(os.listdir(out_dir)):
        if re.match(r"^(kinematic|bullet)-(online|offline)-[0-9]+\.csv$", file_name):
            with open(os.path.join(out_dir, file_name), encoding="utf-8", newline="") as stream:
                every.extend(csv.DictReader(stream))
    order = {"kinematic": 0, "bullet": 1, "online": 0, "offline": 1}
    every.sort(key=lambda r: (order.get(r["sim"], 9), order.get(r["mode"], 9), int(r["robots"])))
    write_csv(os.path.join(out_dir, "swarm_size.csv"), every)
    with open(table_path, "w", encoding="utf-8") as stream:
        stream.write(markdown_table(every))
    return every


def write_csv(path, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=COLUMNS, extrasaction="ignore")
        writer.writeheader()
        for row in rows:
            writer.writerow(row)
    os.replace(tmp, path)


def text(value, digits=None):
    if value in (None, ""):
        return "-"
    if digits is not None:
        try:
            return ("%." + str(digits) + "f") % float(value)
        except ValueError:
            return str(value)
    return str(value)


def failures_text(row):
    if row.get("false_failures") not in (None, ""):
        return text(row["false_failures"])
    if row.get("failures_in_log") not in (None, ""):
        return "%s (log; no report)" % row["failures_in_log"]
    return "-"


def markdown_table(rows):
    lines = ["| sim | mode | N | startup: procs / ready [s] | complete (sim s) | wall [s] | RTF | "
             "latency p50 / p99 [ms] | peak memory: RSS sum / PSS sum [MB] | false failures | left at end / +5 s / after cleanup | "
             "physics-alone RTF, ROS/physics ratio | measured (UTC, load 1 min) | command |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        complete = r.get("complete") in (True, "True")
        completion = ("yes (%s)" % text(r.get("completion_time_s"), 1)) if complete else (
            "no: %s, %s (%s)" % (r.get("status"), text(r.get("ended_by")), text(r.get("sim_time_s"), 1)))
        latency = "-" if r["mode"] != "online" else "%s / %s" % (text(r.get("latency_p50_ms"), 1),
                                                                text(r.get("latency_p99_ms"), 1))
        physics = "-" if r["sim"] != "bullet" else "%s, %s (CPU: %s)" % (
            text(r.get("physics_rtf"), 1), text(r.get("ros_cost_ratio"), 2), text(r.get("cpu_cost_ratio"), 2))
        lines.append("| %s | %s | %s | %s / %s | %s | %s | %s | %s | %s | %s | %s / %s / %s | %s | %s, %s | `%s` |" % (
            r["sim"], r["mode"], r["robots"], text(r.get("procs_started_s"), 1), text(r.get("ready_s"), 1),
            completion, text(r.get("wall_time_s"), 1), text(r.get("real_time_factor"), 1), latency,
            "%s / %s" % (text(r.get("peak_rss_mb"), 0), text(r.get("peak_pss_mb"), 0)), failures_text(r), text(r.get("left_at_end")),
            text(r.get("left_after_5s")), text(r.get("left_after_cleanup")), physics, r.get("date_utc"),
            text(r.get("load_avg_1m"), 1), r.get("rerun")))
    return "\n".join(lines) + "\n"
