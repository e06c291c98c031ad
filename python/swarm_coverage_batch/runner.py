"""scripts/batch: runs an experiment file's grid of launch runs on Dask distributed (a LocalCluster of one
single-threaded worker per core by default, or an existing cluster with --scheduler), with a live progress line,
a results table (results.jsonl + results.csv) and resume: runs already in results.jsonl are not run again."""
import argparse
import os
import signal
import sys
import time

from swarm_coverage_batch import experiment as experiment_file
from swarm_coverage_batch import launch_run
from swarm_coverage_batch.progress import Progress
from swarm_coverage_batch.results import ResultStore, scenario_columns

USAGE_EXIT = 2


def parse_args(argv, repo_root, build_dir):
    parser = argparse.ArgumentParser(
        prog="scripts/batch", description="Headless launch runs of an experiment grid (README, 'Batches').",
        epilog="Exit codes: 0 every run ok, 1 some run failed, timed out or was incomplete, 2 bad input, "
               "130 interrupted (run the same command again to resume).")
    parser.add_argument("experiment", metavar="EXPERIMENT.yaml", nargs="?", help="the experiment file")
    parser.add_argument("--out", metavar="DIR", help="output folder (default: BUILD/batch/NAME, NAME the "
                        "experiment's name); holds results.jsonl, results.csv and runs/KEY/")
    parser.add_argument("--workers", type=int, metavar="N", default=os.cpu_count() or 1,
                        help="LocalCluster workers, one run each (default: the number of cores, %(default)s)")
    parser.add_argument("--scheduler", metavar="tcp://HOST:8786",
                        help="use this running Dask scheduler instead of a LocalCluster")
    parser.add_argument("--retry-failed", action="store_true",
                        help="run again the runs whose recorded status is not ok")
    parser.add_argument("--record", action="store_true",
                        help="keep a rosbag per run (RUN_DIR/run.bag) of the pose, target and count topics")
    parser.add_argument("--dry-run", action="store_true", help="list the runs and exit")
    args, unknown = parser.parse_known_args(argv)
    if unknown:
        parser.error("unknown argument %s" % " ".join("'%s'" % u for u in unknown))
    if args.experiment is None:
        parser.error("no EXPERIMENT.yaml given")
    if args.workers < 1:
        parser.error("--workers must be at least 1")
    if args.scheduler is not None and not args.scheduler.startswith(("tcp://", "tls://", "inproc://")):
        parser.error("--scheduler must be an address like tcp://HOST:8786, not %r" % args.scheduler)
    return args


def kill_stale_runs(runs):
    """Ends the processes that a killed or interrupted invocation left running for these runs; returns how many
    runs had some."""
    left = launch_run.processes_by_run(run.key for run in runs)
    for key, processes in left.items():
        launch_run.end_processes(lambda: launch_run.still_running(processes), grace_s=5.0)
    return len(left)


def make_client(args, out_dir):
    import logging
    from distributed import Client, LocalCluster
    logging.getLogger("distributed").setLevel(logging.WARNING)
    if args.scheduler:
        return Client(args.scheduler, timeout="20s"), None
    # one process per worker, one thread each: one run at a time; Dask's memory watchdog sees only the worker
    # process (the runs are subprocesses), so it is off and each run has its own cap (memory_mb)
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, memory_limit=0,
                           host="127.0.0.1", scheduler_port=0, dashboard_address=None, silence_logs=logging.WARNING,
                           local_directory=os.path.join(out_dir, "dask"))
    return Client(cluster), cluster


def main(argv, repo_root, build_dir):
    args = parse_args(argv, repo_root, build_dir)
    try:
        settings = experiment_file.load_experiment(args.experiment, repo_root)
        runs = experiment_file.expand_runs(settings)
    except experiment_file.ExperimentError as error:
        sys.stderr.write("error: %s\n" % error)
        return USAGE_EXIT
    coverage = os.path.join(build_dir, "devel", "lib", "swarm_coverage", "coverage")
    if not os.access(coverage, os.X_OK):
        sys.stderr.write("error: %s does not exist; run scripts/build first\n" % coverage)
        return USAGE_EXIT
    out_dir = os.path.abspath(args.out or os.path.join(build_dir, "batch", settings["name"]))
    if args.dry_run:
        for run in runs:
            print("%s  %s" % (run.key, run.label()))
        print("%d runs; output in %s" % (len(runs), out_dir))
        return 0

    os.makedirs(os.path.join(out_dir, "runs"), exist_ok=True)
    store = ResultStore(out_dir)
    stale = kill_stale_runs(runs)
    todo = [run for run in runs if not store.finished(run.key, args.retry_failed)]
    progress = Progress(len(runs), len(runs) - len(todo), sys.stderr)
    print("batch %s: %d runs (%d to run, %d finished before%s); results in %s" % (
        settings["name"], len(runs), len(todo), len(runs) - len(todo),
        ", ended %d left-over runs" % stale if stale else "", out_dir), file=sys.stderr)
    keys_in_order = [run.key for run in runs]
    if not todo:
        store.write_csv(keys_in_order)
        return summarize(store, runs)

    injector = os.path.join(repo_root, "python", "swarm_coverage_batch", "fault_injector.py")
    # Ctrl-C ends the batch cleanly even when it was started in the background (where SIGINT starts ignored)
    signal.signal(signal.SIGINT, signal.default_int_handler)
    interrupted = []
    previous_handler = signal.signal(signal.SIGTERM, lambda *_: interrupted.append("SIGTERM") or
                                     (_ for _ in ()).throw(KeyboardInterrupt()))
    client = cluster = None
    try:
        from distributed import as_completed
        client, cluster = make_client(args, out_dir)
        futures = {}
        for run in todo:
            future = client.submit(launch_run.run_scenario, run.key, run.scenario,
                                   os.path.join(out_dir, "runs", run.key), settings["timeout_s"],
                                   settings["memory_mb"], coverage, injector, args.record, key="run-%s-%s" % (
                                       run.key, time.time_ns()), pure=False)
            futures[future] = run
        progress.running = min(len(todo), worker_count(client))
        progress.show()
        for future in as_completed(futures):
            run = futures[future]
            try:
                row = future.result()
            except Exception as error:  # a worker that died: the run is recorded, the batch goes on
                row = {"key": run.key, "status": "error", "error": "worker: %s" % error}
            row.update(scenario_columns(run.scenario))
            store.append(row)
            store.write_csv(keys_in_order)
            if row["status"] == "ok":
                progress.done += 1
            else:
                progress.failed += 1
            left = len(todo) - progress.done - progress.failed
            progress.running = min(left, worker_count(client))
            note = None if row["status"] == "ok" else "run %s (%s): %s, log %s" % (
                run.key, run.label(), row["status"], row.get("log", "-"))
            progress.show(note)
    except KeyboardInterrupt:
        progress.close()
        sys.stderr.write("batch: interrupted; ending the running runs (run the same command again to resume)\n")
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
        kill_stale_runs(todo)
        store.write_csv(keys_in_order)
        return 130
    finally:
        signal.signal(signal.SIGTERM, previous_handler)
    progress.close()
    client.close()
    if cluster is not None:
        cluster.close()
    store.write_csv(keys_in_order)
    return summarize(store, runs)


def worker_count(client):
    try:
        return max(1, len(client.scheduler_info().get("workers", {})))
    except Exception:
        return 1


def summarize(store, runs):
    """Prints the counts by status; 0 when every run is ok."""
    counts = {}
    for run in runs:
        status = store.rows.get(run.key, {}).get("status", "missing")
        counts[status] = counts.get(status, 0) + 1
    print("batch: %s; table %s" % (", ".join("%d %s" % (n, s) for s, n in sorted(counts.items())), store.csv))
    return 0 if counts.get("ok", 0) == len(runs) else 1
