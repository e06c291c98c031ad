"""The agreement study of docs/results-pipeline.md (issue 13): the same coverage problems run in the discrete swarm
simulator (`coverage online`, synchronous and asynchronous) and through the full ROS stack (scripts/batch, with the
kinematic stand-ins and with Bullet), so users learn when the fast simulator stands in faithfully for the stack.

Problems: the thesis's Set 1 (omega 1, 3 robots, 4x4 / 6x6 / 8x8, min c 1) and Set 3 (omega 1, 6x6, 2 / 4 / 6
robots, min c 1) of ch. 5, on `samples` generated maps each (`coverage generate-map --omega 1`, seeds 1..samples),
and the bundled city map with 6 robots (`samples` tie-breaking seeds). Every robot starts at the first free cell,
as in docs/results-online.md. Each simulator sees exactly the same map files, starts and seeds (a paired design).
Writes one CSV row per run (runs.csv); scripts/plot_pipeline.py turns it into the page."""
import csv
import json
import os
import subprocess
import time

from swarm_coverage_batch import runner as batch_runner
from swarm_coverage_batch.experiment import expand_runs, load_experiment

ALGORITHMS = ("nc", "lrta", "ec", "pg")
SIMULATORS = ("discrete-sync", "discrete-async", "ros-kinematic", "ros-bullet")
ASYNC_JITTER = 0.3  # discrete-async: a move takes 1 +- 0.3 time units, as the sigma runs of results-online.md
# (problem id, thesis set, grid size or None for the city map, robots)
PROBLEMS = (
    ("set1_4x4_r3", "Set 1", 4, 3),
    ("set1_6x6_r3", "Sets 1, 3", 6, 3),
    ("set1_8x8_r3", "Set 1", 8, 3),
    ("set3_6x6_r2", "Set 3", 6, 2),
    ("set3_6x6_r4", "Set 3", 6, 4),
    ("set3_6x6_r6", "Set 3", 6, 6),
    ("city_20x20_r6", "city map", None, 6),
)
RUN_COLUMNS = ("problem", "set", "simulator", "algorithm", "robots", "sample", "map", "seed", "status", "complete",
               "max_length", "total_length", "std_length", "completion_time_s", "wall_time_s")


def generate_maps(coverage, maps_dir, samples):
    """The omega-1 sample maps of every grid size: {size: [path, ...]} (generated once, then reused)."""
    os.makedirs(maps_dir, exist_ok=True)
    maps = {}
    for size in sorted({p[2] for p in PROBLEMS if p[2] is not None}):
        maps[size] = []
        for k in range(samples):
            path = os.path.join(maps_dir, "omega1_%dx%d_seed%d.txt" % (size, size, k + 1))
            if not os.path.exists(path):
                subprocess.run([coverage, "generate-map", "--omega", "1", "--size", str(size), "--seed", str(k + 1),
                                path], check=True, stdout=subprocess.DEVNULL)
            maps[size].append(os.path.realpath(path))
    return maps


def problem_instances(maps, city_map, samples):
    """Every (problem, set, robots, sample, map path, seed) of the study."""
    instances = []
    for problem, thesis_set, size, robots in PROBLEMS:
        for k in range(samples):
            if size is None:
                instances.append((problem, thesis_set, robots, k, city_map, k))
            else:
                instances.append((problem, thesis_set, robots, k, maps[size][k], 0))
    return instances


def run_discrete(coverage, instances, work_dir, algorithms=ALGORITHMS):
    """`coverage online` on every instance and algorithm, synchronous and asynchronous; returns the rows."""
    rows = []
    os.makedirs(work_dir, exist_ok=True)
    out = os.path.join(work_dir, "run.json")
    for problem, thesis_set, robots, k, map_path, seed in instances:
        for algorithm in algorithms:
            for simulator, extra in (("discrete-sync", []), ("discrete-async", ["--async", "--jitter",
                                                                                   str(ASYNC_JITTER)])):
                command = [coverage, "online", "--map", map_path, "--robots", str(robots), "--algorithm", algorithm,
                           "--seed", str(seed + 1), "--allow-unreachable", "--out", out] + extra
                started = time.monotonic()
                subprocess.run(command, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                wall = time.monotonic() - started
                with open(out, encoding="utf-8") as stream:
                    report = json.load(stream)
                metrics = report["metrics"]
                rows.append({"problem": problem, "set": thesis_set, "simulator": simulator, "algorithm": algorithm,
                             "robots": robots, "sample": k, "map": map_path, "seed": seed, "status": "ok",
                             "complete": report["coverage"]["complete"], "max_length": metrics["max_length"],
                             "total_length": metrics["total_length"], "std_length": metrics["std_length"],
                             "completion_time_s": "", "wall_time_s": round(wall, 4)})
    return rows


# the city map's runs of EC and PG* in Bullet need more than the monitor's default 600 sim s
CITY_LAUNCH_ARGS = {"timeout": 3000}


def write_experiments(instances, exp_dir, timeout_s, city_map, algorithms=ALGORITHMS):
    """The batch experiment files of the ROS runs, so that the grid of each file is exactly the study's
    instances: one per robot count for the sample maps (their samples differ by map), one per seed for the
    city map (its samples differ by seed). Returns their paths. The run keys hash the scenario, not the file,
    so a file written for fewer algorithms resumes into the same finished runs."""
    os.makedirs(exp_dir, exist_ok=True)
    groups = {}
    for _, _, robots, _, map_path, seed in instances:
        name = "city_r%d_seed%d" % (robots, seed) if map_path == city_map else "samples_r%d" % robots
        groups.setdefault(name, (robots, seed, set()))[2].add(map_path)
    paths = []
    for name, (robots, seed, map_paths) in sorted(groups.items()):
        path = os.path.join(exp_dir, name + ".yaml")
        with open(path, "w", encoding="utf-8") as stream:
            stream.write("# generated by scripts/study-pipeline\nname: %s\n" % name)
            stream.write("maps: [%s]\n" % ", ".join(json.dumps(m) for m in sorted(map_paths)))
            stream.write("modes: [%s]\n" % ", ".join("online:" + a for a in algorithms))
            stream.write("robots: [%d]\nsim: [kinematic, bullet]\nseed: %d\ntimeout_s: %g\n" % (robots, seed,
                                                                                                 timeout_s))
            if name.startswith("city"):
                stream.write("launch_args: %s\n" % json.dumps(CITY_LAUNCH_ARGS))
        paths.append(path)
    return paths


def run_ros(experiments, batch_dir, repo_root, build_dir, workers):
    """scripts/batch on every experiment file (resumable: finished runs are kept); returns the results rows of
    the runs each file's grid has now."""
    rows = []
    for path in experiments:
        name = os.path.splitext(os.path.basename(path))[0]
        out = os.path.join(batch_dir, name)
        code = batch_runner.main([path, "--out", out, "--workers", str(workers)], repo_root, build_dir)
        if code not in (0, 1):
            raise RuntimeError("scripts/batch %s ended with exit %d" % (path, code))
        keys = {run.key for run in expand_runs(load_experiment(path, repo_root))}
        with open(os.path.join(out, "results.jsonl"), encoding="utf-8") as stream:
            finished = {}
            for line in stream:
                if line.strip():
                    row = json.loads(line)
                    finished[row["key"]] = row  # the last row of a run that was rerun
            rows.extend(row for key, row in finished.items() if key in keys)
    return rows


def ros_rows(batch_rows, instances):
    """The study's rows of the ROS runs, matched to the instances by map, robots and seed."""
    index = {(map_path, robots, seed): (problem, thesis_set, k)
             for problem, thesis_set, robots, k, map_path, seed in instances}
    rows = []
    for row in batch_rows:
        match = index.get((row["map"], row["robots"], row["seed"]))
        if match is None:
            continue
        problem, thesis_set, k = match
        rows.append({"problem": problem, "set": thesis_set, "simulator": "ros-" + row["sim"],
                     "algorithm": row["algorithm"], "robots": row["robots"], "sample": k, "map": row["map"],
                     "seed": row["seed"], "status": row["status"], "complete": row.get("complete"),
                     "max_length": row.get("max_length"), "total_length": row.get("total_length"),
                     "std_length": row.get("std_length"), "completion_time_s": row.get("sim_sim_time_s"),
                     "wall_time_s": row.get("wall_time_s")})
    return rows


def write_runs_csv(rows, path):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    order = {name: i for i, name in enumerate(SIMULATORS)}
    rows = sorted(rows, key=lambda r: (r["problem"], r["algorithm"], order[r["simulator"]], int(r["sample"])))
    temporary = path + ".tmp"
    with open(temporary, "w", encoding="utf-8", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=RUN_COLUMNS, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    os.replace(temporary, path)


def kept_rows(path, algorithms):
    """The rows of DATA_DIR/runs.csv of the algorithms a restricted study does not rerun ([] without the file)."""
    if not os.path.exists(path):
        return []
    with open(path, encoding="utf-8") as stream:
        return [row for row in csv.DictReader(stream) if row["algorithm"] not in algorithms]


def run_study(repo_root, build_dir, samples, workers, work_dir, data_dir, timeout_s, skip_ros=False,
              algorithms=ALGORITHMS):
    """The study: maps, discrete runs, ROS batches, DATA_DIR/runs.csv. With fewer `algorithms` only their runs
    are made, and the other algorithms' rows of the existing runs.csv are kept. Returns the number of rows."""
    unknown = [a for a in algorithms if a not in ALGORITHMS]
    if unknown or not algorithms:
        raise ValueError("algorithms must be some of %s, not %s" % (",".join(ALGORITHMS), ",".join(algorithms)))
    coverage = os.path.join(build_dir, "devel", "lib", "swarm_coverage", "coverage")
    maps = generate_maps(coverage, os.path.join(work_dir, "maps"), samples)
    city_map = os.path.realpath(os.path.join(repo_root, "maps", "city_20x20.txt"))
    instances = problem_instances(maps, city_map, samples)
    runs_path = os.path.join(data_dir, "runs.csv")
    rows = kept_rows(runs_path, algorithms)
    rows += run_discrete(coverage, instances, os.path.join(work_dir, "discrete"), algorithms)
    if not skip_ros:
        experiments = write_experiments(instances, os.path.join(work_dir, "experiments"), timeout_s, city_map,
                                        algorithms)
        rows += ros_rows(run_ros(experiments, os.path.join(work_dir, "batch"), repo_root, build_dir, workers),
                         instances)
    write_runs_csv(rows, runs_path)
    return len(rows)
