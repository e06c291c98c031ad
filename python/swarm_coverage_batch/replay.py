"""scripts/replay (issue 13): the pictures of a run recorded with `scripts/batch --record`, drawn again from its
rosbag through the project's own renderer (SceneRenderer, via the ROS-free render_replay tool).

The bag's `quad_<i>/pose` messages are written, in time order, to a pose log (`ROBOT X Y Z` per line), which
render_replay turns into trails and physical cell visits (FlightRecorder: the rule bullet_sim's own pictures use)
and then into top_view.png, perspective_view.png and heat_map.png. The map is the one named in the run's
report.json beside the bag, or --map."""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

POSE_TOPIC = re.compile(r"^/?quad_([0-9]+)/pose$")


class ReplayError(Exception):
    """Bad input; the message names the file or option."""


def map_of_run(bag_path):
    """The map file named by report.json in the bag's folder (a batch run's folder), or None."""
    report = os.path.join(os.path.dirname(os.path.abspath(bag_path)), "report.json")
    try:
        with open(report, encoding="utf-8") as stream:
            return json.load(stream)["map"]["file"]
    except (OSError, ValueError, KeyError, TypeError):
        return None


def write_pose_log(bag_path, log_path):
    """Writes the bag's quad_<i>/pose positions to log_path in time order; returns {robot: poses}.
    @throw ReplayError for a missing or unreadable bag, or one without pose messages."""
    import rosbag  # Debian's python3-rosbag, imported here so that --help works without it
    if not os.path.isfile(bag_path):
        raise ReplayError("%s: no such bag file" % bag_path)
    try:
        bag = rosbag.Bag(bag_path)
    except Exception as error:  # rosbag raises ROSBagException, ROSBagFormatException, struct/OS errors
        raise ReplayError("%s: not a readable rosbag (%s)" % (bag_path, error))
    counts = {}
    try:
        topics = sorted(bag.get_type_and_topic_info().topics)
        pose_topics = [t for t in topics if POSE_TOPIC.match(t)]
        if not pose_topics:
            raise ReplayError("%s: has no quad_<i>/pose messages to draw (topics in it: %s); record the run with "
                              "scripts/batch --record" % (bag_path, ", ".join(topics) or "none"))
        with open(log_path, "w", encoding="utf-8") as log:
            log.write("# poses of %s: ROBOT X Y Z [m, map frame], in time order\n" % bag_path)
            for topic, message, _ in bag.read_messages(topics=pose_topics):
                robot = int(POSE_TOPIC.match(topic).group(1))
                p = message.pose.position
                log.write("%d %.6f %.6f %.6f\n" % (robot, p.x, p.y, p.z))
                counts[robot] = counts.get(robot, 0) + 1
    except ReplayError:
        raise
    except Exception as error:  # a bag cut short while it was written: its chunks cannot be read
        raise ReplayError("%s: cannot be read to the end (%s)" % (bag_path, error))
    finally:
        bag.close()
    return counts


def parse_args(argv):
    parser = argparse.ArgumentParser(prog="scripts/replay", description="The top view, perspective view and heat "
                                     "map of a recorded run, drawn again from its rosbag.")
    parser.add_argument("bag", metavar="BAG", help="a run's bag (scripts/batch --record: RUN_DIR/run.bag)")
    parser.add_argument("--map", help="the run's map file (default: the one report.json beside the bag names)")
    parser.add_argument("--out", help="folder of the pictures (default: the bag's path without .bag + _replay)")
    parser.add_argument("--building-height", type=float, default=10.0, help="height of the buildings [m]")
    parser.add_argument("--size", type=int, default=800, help="picture width and height [px]")
    return parser.parse_args(argv)


def main(argv, build_dir):
    """Exit code: 0 pictures written (their paths on stdout), 2 bad input (nothing written), 1 render failure."""
    args = parse_args(argv)
    tool = os.path.join(build_dir, "devel", "lib", "swarm_coverage", "render_replay")
    try:
        if not os.access(tool, os.X_OK):
            raise ReplayError("%s is not built; run scripts/build --target render_replay" % tool)
        if not os.path.isfile(args.bag):
            raise ReplayError("%s: no such bag file" % args.bag)
        map_path = args.map or map_of_run(args.bag)
        if map_path is None:
            raise ReplayError("%s: no report.json beside it names the map; give --map MAP" % args.bag)
        out = args.out or (args.bag[:-4] if args.bag.endswith(".bag") else args.bag) + "_replay"
        with tempfile.TemporaryDirectory(prefix="replay_") as scratch:
            log_path = os.path.join(scratch, "poses.txt")
            counts = write_pose_log(args.bag, log_path)
            proc = subprocess.run([tool, "--map", map_path, "--poses", log_path, "--out", out, "--building-height",
                                   repr(args.building_height), "--size", str(args.size)],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    except ReplayError as error:
        print("error: %s" % error, file=sys.stderr)
        return 2
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr.replace(log_path, "the poses of " + args.bag))
        return proc.returncode
    print("replay: %d robots, %d poses from %s" % (len(counts), sum(counts.values()), args.bag), file=sys.stderr)
    sys.stdout.write(proc.stdout)
    return 0
