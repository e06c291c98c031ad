"""Count-update latency on updateLRTACount (issue 11, item 5): joins the per-node wall-clock logs that the online
quad nodes write with ~latency_log (include/swarm_coverage/ros/update_latency_log.h) and gives, per update
(robot, seq), the time from its publication to its delivery to the LAST subscriber (the latest receive time over
all the run's logging nodes, the sender's own echo included), and the percentiles of those latencies.

An update that some logging node never received (the run ended first, or that node died) has no "last subscriber"
time: it is counted as `partial` and left out of the percentiles, since its latency would be understated."""
import glob
import math
import os

HEADER = "event,node,robot,seq,wall_ns"


class LatencyLogError(ValueError):
    """A latency log that is not in the format of update_latency_log.h."""


def read_log(path):
    """The events of one node's log as (event, node, robot, seq, wall_ns) tuples. A last line cut short (a node
    killed while writing) is ignored; any other malformed line raises LatencyLogError naming FILE:LINE."""
    events = []
    with open(path, encoding="utf-8") as stream:
        lines = stream.read().split("\n")
    if not lines or lines[0] != HEADER:
        raise LatencyLogError("%s:1: expected the header %r" % (path, HEADER))
    complete = lines[1:-1]  # the text after the last newline is an unfinished line (or empty)
    for number, line in enumerate(complete, start=2):
        fields = line.split(",")
        if len(fields) != 5 or fields[0] not in ("pub", "recv"):
            raise LatencyLogError("%s:%d: expected pub|recv,NODE,ROBOT,SEQ,NS, not %r" % (path, number, line))
        try:
            events.append((fields[0], int(fields[1]), int(fields[2]), int(fields[3]), int(fields[4])))
        except ValueError:
            raise LatencyLogError("%s:%d: not integers: %r" % (path, number, line))
    return events


def read_logs(folder):
    """The events of every quad_*_updates.csv in folder (one file per node), and the number of files."""
    paths = sorted(glob.glob(os.path.join(folder, "quad_*_updates.csv")))
    events = []
    for path in paths:
        events.extend(read_log(path))
    return events, len(paths)


def join(events):
    """Per update (robot, seq): (publish wall_ns, last receive wall_ns or None when some receiver missed it).

    The receivers are the nodes that logged at least one receive. An update that was never published in the logs
    (its sender did not log) is left out."""
    published = {}
    receives = {}
    receivers = set()
    for event, node, robot, seq, wall_ns in events:
        key = (robot, seq)
        if event == "pub":
            published[key] = wall_ns
        else:
            receivers.add(node)
            receives.setdefault(key, {})
            # a node gets each update once; keep the first time should a log hold a repeat
            receives[key].setdefault(node, wall_ns)
    joined = {}
    for key, publish_ns in published.items():
        got = receives.get(key, {})
        joined[key] = (publish_ns, max(got.values()) if len(got) == len(receivers) and got else None)
    return joined


def percentile(values, q):
    """The nearest-rank q-th percentile (0 < q <= 100) of a non-empty list: the smallest value such that at least
    q % of the values are at most it."""
    if not values:
        raise ValueError("percentile of no values")
    if not 0 < q <= 100:
        raise ValueError("percentile q must be in (0, 100], not %r" % q)
    ordered = sorted(values)
    rank = int(math.ceil(q / 100.0 * len(ordered)))
    return ordered[max(rank, 1) - 1]


def summarize(joined):
    """Figures of the joined updates: updates (with a last-subscriber time), partial (without), p50_ms, p99_ms and
    max_ms of publish -> last subscriber (None when there are no complete updates), first_publish_ns."""
    latencies_ns = [last - publish for publish, last in joined.values() if last is not None]
    summary = {"updates": len(latencies_ns), "partial": len(joined) - len(latencies_ns),
               "first_publish_ns": min((publish for publish, _ in joined.values()), default=None)}
    for name, q in (("p50_ms", 50), ("p99_ms", 99), ("max_ms", 100)):
        summary[name] = round(percentile(latencies_ns, q) / 1e6, 3) if latencies_ns else None
    return summary


def summarize_folder(folder):
    """summarize(join(...)) of a run's latency folder, plus `nodes`: how many node logs it had."""
    events, nodes = read_logs(folder)
    summary = summarize(join(events))
    summary["nodes"] = nodes
    return summary
