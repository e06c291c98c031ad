#!/usr/bin/python3
"""ctest replay_test: scripts/replay draws a recorded run's pictures from its bag (issue 13).

The test writes the bag itself with rosbag's Python API: two robots flying known paths over the 10 x 10 free map
(1 m cells). Robot 0 flies row 0 from column 0 to 9 and back to column 5, robot 1 row 5 from column 0 to 3, so the
heat map has 4 cells entered twice (the hottest colour), 10 entered once (heatColour(0.5)) and 86 white ones, and
the top view has robot 0's trail across 0.9 of the map's width near its top and robot 1's across 0.3 at its middle.
The pictures' pixels are checked against that. Bad bags (missing, not a bag, without poses) and a missing map exit
2 naming the file, and write nothing. usage: replay_test.py --build BUILD_DIR"""
import argparse
import colorsys
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

import numpy
import rosbag
import rospy
from geometry_msgs.msg import PoseStamped
from PIL import Image
from std_msgs.msg import Float32

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = None
MAP = os.path.join(SOURCE, "maps", "free_10x10.txt")  # 10 x 10 free cells of 1 m; row r at y = 9.5 - r
BLUE = (31, 119, 180)    # vehicleColour(0)
ORANGE = (255, 127, 14)  # vehicleColour(1)
GROUND = (225, 225, 218)  # kGroundColour


def heat_colour(t):
    """scene_renderer.h heatColour: hue 240 deg (t = 0) to 0 deg (t = 1), full saturation, value 0.95."""
    return tuple(round(255 * c) for c in colorsys.hsv_to_rgb((240.0 * (1.0 - t)) / 360.0, 1.0, 0.95))


def line(x0, x1, y, step=0.05):
    n = int(round(abs(x1 - x0) / step))
    return [(x0 + (x1 - x0) * k / n, y) for k in range(n + 1)]


def pixels_of(image, colour, tolerance=3):
    return numpy.all(numpy.abs(image - numpy.array(colour)) <= tolerance, axis=2)


def extent(mask):
    """(left, right, top, bottom) of the True pixels."""
    rows, cols = numpy.nonzero(mask)
    return cols.min(), cols.max(), rows.min(), rows.max()


class ReplayTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="replay_test_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def replay(self, *args):
        env = dict(os.environ, SWARM_COVERAGE_BUILD=BUILD)
        return subprocess.run([os.path.join(SOURCE, "scripts", "replay")] + list(args), stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, universal_newlines=True, env=env, timeout=120)

    def write_bag(self, name, paths):
        """A bag with robot i's poses at height 1 m, interleaved in time as a run records them."""
        path = os.path.join(self.tmp, name)
        with rosbag.Bag(path, "w") as bag:
            longest = max(len(p) for p in paths)
            for k in range(longest):
                for robot, points in enumerate(paths):
                    if k >= len(points):
                        continue
                    message = PoseStamped()
                    message.header.frame_id = "map"
                    message.header.stamp = rospy.Time(1.0 + 0.01 * k)
                    message.pose.position.x, message.pose.position.y = points[k]
                    message.pose.position.z = 1.0
                    message.pose.orientation.w = 1.0
                    bag.write("/quad_%d/pose" % robot, message, message.header.stamp)
            bag.write("/coverage", Float32(0.5), rospy.Time(2.0))
        return path

    def test_the_pictures_show_the_recorded_trails_and_visits(self):
        robot0 = line(0.5, 9.5, 9.5) + line(9.5, 5.5, 9.5)[1:]
        robot1 = line(0.5, 3.5, 4.5)
        bag = self.write_bag("run.bag", [robot0, robot1])
        out = os.path.join(self.tmp, "pictures")
        proc = self.replay(bag, "--map", MAP, "--out", out)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        written = proc.stdout.split()
        self.assertEqual([os.path.basename(p) for p in written], ["top_view.png", "perspective_view.png",
                                                                  "heat_map.png"])
        self.assertIn("2 robots, %d poses" % (len(robot0) + len(robot1)), proc.stderr)

        heat = numpy.asarray(Image.open(os.path.join(out, "heat_map.png")).convert("RGB")).astype(int)
        hot = pixels_of(heat, heat_colour(1.0)).sum()    # 4 cells entered twice (and the colour bar's top)
        warm = pixels_of(heat, heat_colour(0.5)).sum()   # 10 cells entered once (and a row of the bar)
        self.assertGreater(hot, 4 * 1000)  # a cell is about 60 x 60 px
        self.assertAlmostEqual(warm / hot, 10 / 4, delta=0.15)
        # the hottest cells lie in the top row, right of its middle (columns 5-8 of 10)
        left, right, top, bottom = extent(pixels_of(heat, heat_colour(1.0)) & (numpy.arange(800) < 700)[None, :])
        map_left, map_right, map_top, map_bottom = extent(pixels_of(heat, (255, 255, 255), 0) == 0)
        cell = (map_bottom - map_top) / 10.0
        # (cell borders are grid lines: a cell's colour stops a pixel or two short of its edges)
        self.assertAlmostEqual(((top + bottom) / 2 - map_top) / cell, 0.5, delta=0.1)
        self.assertAlmostEqual(((left + right) / 2 - map_left) / cell, 7.0, delta=0.1)
        self.assertAlmostEqual((right - left) / cell, 4.0, delta=0.2)
        self.assertAlmostEqual((bottom - top) / cell, 1.0, delta=0.2)

        top_view = numpy.asarray(Image.open(os.path.join(out, "top_view.png")).convert("RGB")).astype(int)
        g_left, g_right, g_top, g_bottom = extent(pixels_of(top_view, GROUND, 0))
        width, height = g_right - g_left, g_bottom - g_top
        for colour, span, row in ((BLUE, 0.9, 0), (ORANGE, 0.3, 5)):
            left, right, top, bottom = extent(pixels_of(top_view, colour, 2))
            self.assertAlmostEqual((right - left) / width, span, delta=0.025, msg=colour)
            self.assertAlmostEqual((left - g_left) / width, 0.05, delta=0.02, msg=colour)
            self.assertAlmostEqual(((top + bottom) / 2 - g_top) / height, (row + 0.5) / 10, delta=0.02, msg=colour)

    def test_the_map_comes_from_the_report_beside_the_bag(self):
        bag = self.write_bag("run.bag", [line(0.5, 2.5, 0.5)])
        with open(os.path.join(self.tmp, "report.json"), "w", encoding="utf-8") as stream:
            stream.write('{"map": {"file": "%s", "width": 10, "height": 10}}\n' % MAP)
        proc = self.replay(bag)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        self.assertTrue(os.path.isfile(os.path.join(self.tmp, "run_replay", "heat_map.png")))

    def expect_refused(self, args, *fragments):
        out = os.path.join(self.tmp, "refused")
        proc = self.replay(*(list(args) + ["--out", out]))
        self.assertEqual(proc.returncode, 2, proc.stdout + proc.stderr)
        for fragment in fragments:
            self.assertIn(fragment, proc.stderr)
        self.assertFalse(os.path.exists(out), "a refused replay wrote %s" % out)

    def test_bad_bags_and_maps_exit_2_naming_the_file(self):
        missing = os.path.join(self.tmp, "missing.bag")
        self.expect_refused([missing, "--map", MAP], "error: %s: no such bag file" % missing)
        garbage = os.path.join(self.tmp, "garbage.bag")
        with open(garbage, "wb") as stream:
            stream.write(b"#ROSBAG V2.0\n" + bytes(range(256)) * 8)
        self.expect_refused([garbage, "--map", MAP], "error: %s: not a readable rosbag" % garbage)
        empty = os.path.join(self.tmp, "no_poses.bag")
        with rosbag.Bag(empty, "w") as bag:
            bag.write("/coverage", Float32(1.0), rospy.Time(1.0))
        self.expect_refused([empty, "--map", MAP], empty, "no quad_<i>/pose messages", "/coverage")
        good = self.write_bag("good.bag", [line(0.5, 2.5, 0.5)])
        self.expect_refused([good], good, "--map")  # no report.json beside it
        self.expect_refused([good, "--map", os.path.join(self.tmp, "none.txt")], "none.txt")
        self.expect_refused([good, "--map", MAP, "--size", "0"], "--size")

    def test_help(self):
        proc = self.replay("--help")
        self.assertEqual(proc.returncode, 0)
        self.assertIn("usage: scripts/replay BAG", proc.stdout)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", required=True, help="the build folder (with devel/lib/swarm_coverage)")
    args, rest = parser.parse_known_args()
    BUILD = os.path.abspath(args.build)
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
