"""Experiment files of scripts/batch: a YAML grid of launch runs, checked whole before anything runs.

An experiment file names the maps, modes, robot counts, visits, starts, simulators, faults and repetitions of a
batch (README, "Batches"); `load_experiment` checks every key and value and `expand_runs` turns the grid into one
`RunSpec` per launch run, each keyed by a hash of its scenario so an interrupted batch can resume
(thesis ch. 5 ran its tables the same way: every configuration, many seeded samples)."""
import hashlib
import json
import os

import yaml

ONLINE_ALGORITHMS = ("nc", "lrta", "ec", "pg")
# kernelNode's planners (offline.launch's list; empty = its default: improved, or partition on large maps)
OFFLINE_PLANNERS = ("", "greedy-nn", "greedy-astar", "greedy-fw", "greedy-fw-fast", "improved", "partition")
SIMS = ("kinematic", "bullet")
MAP_SUFFIXES = (".txt", ".grid", ".map", ".yaml", ".yml", ".adj")

# every top-level key: (required, default)
TOP_LEVEL_KEYS = {
    "name": (False, None),
    "maps": (True, None),
    "modes": (True, None),
    "robots": (True, None),
    "min_visits": (False, [1]),
    "starts": (False, ["first"]),
    "sim": (False, ["kinematic"]),
    "faults": (False, ["none"]),
    "repetitions": (False, 1),
    "seed": (False, 0),
    "timeout_s": (False, 600.0),
    "memory_mb": (False, 4096),
    "launch_args": (False, {}),
}
# launch args the runner sets itself, so an experiment may not override them
RUNNER_LAUNCH_ARGS = ("map", "robots", "algorithm", "min_visits", "starts", "sim", "report", "seed", "required",
                      "allow_unreachable", "drop_probability")


class ExperimentError(Exception):
    """A bad experiment file; the message names the file and the key."""


class RunSpec:
    """One launch run of a batch: its scenario (what it runs) and its key (a hash of the scenario)."""

    def __init__(self, scenario):
        self.scenario = scenario
        blob = json.dumps(scenario, sort_keys=True, separators=(",", ":")).encode("utf-8")
        self.key = hashlib.sha256(blob).hexdigest()[:16]

    def label(self):
        s = self.scenario
        what = s["algorithm"] if s["mode"] == "online" else "offline:%s" % (s["planner"] or "default")
        return "%s %s %s N=%d c=%d %s %s rep %d" % (os.path.basename(s["map"]), what, s["sim"], s["robots"],
                                                   s["min_visits"], s["starts"], s["fault"]["name"],
                                                   s["repetition"])

    def __repr__(self):
        return "RunSpec(%s, %s)" % (self.key, self.label())


def _fail(path, key, what):
    raise ExperimentError("%s: %s: %s" % (path, key, what))


def _as_list(path, key, value):
    if isinstance(value, list):
        if not value:
            _fail(path, key, "must not be an empty list")
        return value
    return [value]


def _int_at_least(path, key, value, low):
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        _fail(path, key, "must be an integer >= %d, not %r" % (low, value))
    return value


def _positive_number(path, key, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not value > 0 or value != value:
        _fail(path, key, "must be a number > 0, not %r" % (value,))
    if value == float("inf"):
        _fail(path, key, "must be finite")
    return float(value)


def _resolve_map(path, index, value, search_dirs):
    key = "maps[%d]" % index
    if not isinstance(value, str) or not value:
        _fail(path, key, "must be a map file path, not %r" % (value,))
    if not value.lower().endswith(MAP_SUFFIXES):
        _fail(path, key, "'%s' is not a map file (one of %s)" % (value, ", ".join(MAP_SUFFIXES)))
    candidates = [value] if os.path.isabs(value) else [os.path.join(d, value) for d in search_dirs]
    for candidate in candidates:
        if os.path.isfile(candidate):
            return os.path.realpath(candidate)
    _fail(path, key, "map '%s' does not exist (looked at %s)" % (value, ", ".join(candidates)))


def _parse_mode(path, index, value):
    key = "modes[%d]" % index
    if isinstance(value, str):  # "online:nc", "offline", "offline:partition"
        mode, _, name = value.partition(":")
        value = {"mode": mode, ("algorithm" if mode == "online" else "planner"): name}
    if not isinstance(value, dict):
        _fail(path, key, "must be 'online:ALGORITHM', 'offline[:PLANNER]' or a mapping, not %r" % (value,))
    mode = value.get("mode")
    if mode == "online":
        allowed = {"mode", "algorithm"}
        algorithm = value.get("algorithm")
        if algorithm not in ONLINE_ALGORITHMS:
            _fail(path, key + ".algorithm", "must be one of %s, not %r" % (", ".join(ONLINE_ALGORITHMS), algorithm))
        result = {"mode": "online", "algorithm": algorithm, "planner": ""}
    elif mode == "offline":
        allowed = {"mode", "planner"}
        planner = value.get("planner") or ""
        if planner not in OFFLINE_PLANNERS:
            _fail(path, key + ".planner", "must be one of %s (or empty), not %r" % (", ".join(OFFLINE_PLANNERS[1:]),
                                                                                   planner))
        result = {"mode": "offline", "algorithm": "", "planner": planner}
    else:
        _fail(path, key + ".mode", "must be 'online' or 'offline', not %r" % (mode,))
    for extra in sorted(set(value) - allowed):
        _fail(path, "%s.%s" % (key, extra), "unknown key (a %s mode takes %s)" % (mode, ", ".join(sorted(allowed))))
    return result


def _parse_starts(path, index, value):
    key = "starts[%d]" % index
    if value in ("first", "spread"):
        return value
    if isinstance(value, int) and not isinstance(value, bool):
        value = str(value)
    if isinstance(value, str):
        ids = [part.strip() for part in value.split(",")]
        if ids and all(part.isdigit() for part in ids):
            return ",".join(ids)
    _fail(path, key, "must be 'first', 'spread' or vertex ids like '0,5,17', not %r" % (value,))


def _parse_fault(path, index, value):
    """A fault: 'none', or a mapping with a robot failure (kill_robot and at_s), a message loss (loss: the
    probability that an online robot drops an update of another robot) or both, and an optional name. Only the
    keys given enter the scenario, so the hashes of the runs without loss stay as they were."""
    key = "faults[%d]" % index
    if value == "none" or value is None:
        return {"name": "none"}
    if not isinstance(value, dict):
        _fail(path, key, "must be 'none' or a mapping with kill_robot and at_s and/or loss, not %r" % (value,))
    for extra in sorted(set(value) - {"name", "kill_robot", "at_s", "loss"}):
        _fail(path, "%s.%s" % (key, extra), "unknown key (a fault takes name, kill_robot, at_s, loss)")
    if ("kill_robot" in value) != ("at_s" in value):
        _fail(path, key, "a robot failure needs both kill_robot and at_s")
    if "kill_robot" not in value and "loss" not in value:
        _fail(path, key, "a fault needs kill_robot and at_s, or loss")
    fault = {}
    names = []
    if "kill_robot" in value:
        fault["kill_robot"] = _int_at_least(path, key + ".kill_robot", value["kill_robot"], 0)
        fault["at_s"] = _positive_number(path, key + ".at_s", value["at_s"])
        names.append("kill%d@%gs" % (fault["kill_robot"], fault["at_s"]))
    if "loss" in value:
        loss = value["loss"]
        if isinstance(loss, bool) or not isinstance(loss, (int, float)) or not 0.0 < loss <= 1.0:
            _fail(path, key + ".loss", "must be a probability in (0, 1], not %r" % (loss,))
        fault["loss"] = float(loss)
        names.append("loss%g" % fault["loss"])
    name = value.get("name") or "+".join(names)
    if not isinstance(name, str):
        _fail(path, key + ".name", "must be a string")
    fault["name"] = name
    return fault


def load_experiment(path, repo_root):
    """Reads and checks the experiment file at path; returns its settings as a dict of plain values.
    Map paths are resolved against the file's folder, then the repository root. @throw ExperimentError."""
    try:
        with open(path, encoding="utf-8") as stream:
            raw = yaml.safe_load(stream)
    except OSError as error:
        raise ExperimentError("%s: cannot be read: %s" % (path, error.strerror))
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = ":%d" % (mark.line + 1) if mark is not None else ""
        raise ExperimentError("%s%s: not valid YAML: %s" % (path, where, getattr(error, "problem", error)))
    if not isinstance(raw, dict):
        raise ExperimentError("%s: must be a YAML mapping of the keys %s" % (path, ", ".join(TOP_LEVEL_KEYS)))
    for key in raw:
        if key not in TOP_LEVEL_KEYS:
            _fail(path, key, "unknown key (known: %s)" % ", ".join(TOP_LEVEL_KEYS))
    settings = {}
    for key, (required, default) in TOP_LEVEL_KEYS.items():
        if key not in raw or raw[key] is None:
            if required:
                _fail(path, key, "missing (required)")
            settings[key] = default
        else:
            settings[key] = raw[key]

    search_dirs = [os.path.dirname(os.path.abspath(path)), repo_root]
    settings["maps"] = [_resolve_map(path, i, m, search_dirs)
                        for i, m in enumerate(_as_list(path, "maps", settings["maps"]))]
    settings["modes"] = [_parse_mode(path, i, m) for i, m in enumerate(_as_list(path, "modes", settings["modes"]))]
    settings["robots"] = [_int_at_least(path, "robots[%d]" % i, n, 1)
                          for i, n in enumerate(_as_list(path, "robots", settings["robots"]))]
    for i, n in enumerate(settings["robots"]):
        if n > 1000:
            _fail(path, "robots[%d]" % i, "must be at most 1000, not %d" % n)
    settings["min_visits"] = [_int_at_least(path, "min_visits[%d]" % i, c, 1)
                              for i, c in enumerate(_as_list(path, "min_visits", settings["min_visits"]))]
    settings["starts"] = [_parse_starts(path, i, s) for i, s in enumerate(_as_list(path, "starts", settings["starts"]))]
    sims = _as_list(path, "sim", settings["sim"])
    for i, sim in enumerate(sims):
        if sim not in SIMS:
            _fail(path, "sim[%d]" % i, "must be one of %s, not %r" % (", ".join(SIMS), sim))
    settings["sim"] = sims
    settings["faults"] = [_parse_fault(path, i, f) for i, f in enumerate(_as_list(path, "faults", settings["faults"]))]
    settings["repetitions"] = _int_at_least(path, "repetitions", settings["repetitions"], 1)
    settings["seed"] = _int_at_least(path, "seed", settings["seed"], 0)
    settings["timeout_s"] = _positive_number(path, "timeout_s", settings["timeout_s"])
    settings["memory_mb"] = _int_at_least(path, "memory_mb", settings["memory_mb"], 64)
    launch_args = settings["launch_args"]
    if not isinstance(launch_args, dict):
        _fail(path, "launch_args", "must be a mapping of launch arg names to values")
    for name, value in launch_args.items():
        if name in RUNNER_LAUNCH_ARGS:
            _fail(path, "launch_args.%s" % name, "is set by the runner from the grid; use the grid's key instead")
        if not isinstance(name, str) or not name.replace("_", "").isalnum():
            _fail(path, "launch_args.%s" % name, "is not a launch arg name")
        if isinstance(value, (dict, list)) or value is None:
            _fail(path, "launch_args.%s" % name, "must be a single value, not %r" % (value,))
    settings["launch_args"] = {str(k): str(v).lower() if isinstance(v, bool) else str(v) for k, v in launch_args.items()}
    if settings["name"] is None:
        settings["name"] = os.path.splitext(os.path.basename(path))[0]
    for index, fault in enumerate(settings["faults"]):
        if "kill_robot" in fault and fault["kill_robot"] >= min(settings["robots"]):
            _fail(path, "faults[%d].kill_robot" % index, "robot %d does not exist in a run of %d robots" % (
                fault["kill_robot"], min(settings["robots"])))
        if "loss" in fault and any(mode["mode"] != "online" for mode in settings["modes"]):
            _fail(path, "faults[%d].loss" % index, "drops the online robots' updateLRTACount messages; the offline "
                  "modes of this file have none (put them in a file of their own)")
    for index, starts in enumerate(settings["starts"]):
        count = len(starts.split(",")) if starts not in ("first", "spread") else 1
        if count > 1 and any(n != count for n in settings["robots"]):
            _fail(path, "starts[%d]" % index, "gives %d starts, but a run has %s robots (give one id for all)" % (
                count, "/".join(str(n) for n in settings["robots"])))
    return settings


def expand_runs(settings):
    """The batch's runs, the grid expanded in a fixed order (map, mode, sim, robots, visits, starts, fault,
    repetition); a run's seed is the experiment's seed + its repetition index."""
    runs = []
    for map_path in settings["maps"]:
        for mode in settings["modes"]:
            for sim in settings["sim"]:
                for robots in settings["robots"]:
                    for visits in settings["min_visits"]:
                        for starts in settings["starts"]:
                            for fault in settings["faults"]:
                                for repetition in range(settings["repetitions"]):
                                    runs.append(RunSpec({
                                        "map": map_path, "mode": mode["mode"], "algorithm": mode["algorithm"],
                                        "planner": mode["planner"], "sim": sim, "robots": robots,
                                        "min_visits": visits, "starts": starts, "fault": fault,
                                        "repetition": repetition, "seed": settings["seed"] + repetition,
                                        "launch_args": settings["launch_args"],
                                    }))
    keys = {}
    for run in runs:  # identical scenarios (a map listed twice) would share a key and a results row
        if run.key in keys:
            raise ExperimentError("the grid lists the same run twice: %s" % run.label())
        keys[run.key] = run
    return runs
