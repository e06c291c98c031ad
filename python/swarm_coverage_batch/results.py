"""The results table of a batch: one row per run, appended to results.jsonl as each run ends (the resume
record) and rewritten as results.csv (atomically) from it."""
import csv
import json
import os

# the columns that come first in results.csv, in this order; every other field of a row follows, sorted
LEADING_COLUMNS = ("key", "status", "map", "mode", "algorithm", "planner", "sim", "robots", "min_visits", "starts",
                   "fault", "repetition", "seed", "complete", "max_length", "total_length", "std_length",
                   "lower_bound", "completion_time_s", "distance_m_total", "distance_m_max", "energy_j_total",
                   "energy_j_max", "wall_time_s", "peak_rss_mb", "log")
FINISHED_STATUSES = ("ok", "incomplete", "failed", "timeout", "memory_limit", "error")
SUCCESS_STATUSES = ("ok",)


def scenario_columns(scenario):
    """A scenario as flat columns (the fault by its name)."""
    columns = dict(scenario)
    columns["fault"] = scenario["fault"]["name"]
    columns["launch_args"] = " ".join("%s:=%s" % item for item in sorted(scenario["launch_args"].items()))
    return columns


class ResultStore:
    """results.jsonl and results.csv in a batch's output folder."""

    def __init__(self, out_dir):
        self.jsonl = os.path.join(out_dir, "results.jsonl")
        self.csv = os.path.join(out_dir, "results.csv")
        self.rows = {}
        if os.path.exists(self.jsonl):
            with open(self.jsonl, encoding="utf-8") as stream:
                for line in stream:
                    line = line.strip()
                    if not line:
                        continue
                    try:
                        row = json.loads(line)
                    except ValueError:
                        continue  # a line cut by a killed runner: that run is simply not finished
                    if row.get("key") and row.get("status") in FINISHED_STATUSES:
                        self.rows[row["key"]] = row

    def finished(self, key, retry_failed=False):
        """Whether the run with this key has a row (with retry_failed: a successful one)."""
        row = self.rows.get(key)
        if row is None:
            return False
        return row["status"] in SUCCESS_STATUSES or not retry_failed

    def append(self, row):
        """Records a finished run: one JSON line, flushed to disk before this returns."""
        self.rows[row["key"]] = row
        with open(self.jsonl, "a", encoding="utf-8") as stream:
            stream.write(json.dumps(row, sort_keys=True) + "\n")
            stream.flush()
            os.fsync(stream.fileno())

    def write_csv(self, keys_in_order):
        """results.csv of the rows of keys_in_order that have finished, written to a temporary file and renamed."""
        rows = [self.rows[key] for key in keys_in_order if key in self.rows]
        present = set()
        for row in rows:
            present.update(row)
        columns = [c for c in LEADING_COLUMNS if c in present] + sorted(present - set(LEADING_COLUMNS))
        temporary = self.csv + ".tmp"
        with open(temporary, "w", encoding="utf-8", newline="") as stream:
            writer = csv.DictWriter(stream, fieldnames=columns, extrasaction="ignore")
            writer.writeheader()
            for row in rows:
                writer.writerow(row)
        os.replace(temporary, self.csv)
