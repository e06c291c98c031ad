#!/usr/bin/python3
"""Unit tests of swarm_coverage_field.coordinates against hand-computed values (issue 12)."""
import math
import unittest

from swarm_coverage_field.coordinates import (LocalFrame, TargetLimits, cell_centre, enu_to_ned, enu_yaw_to_ned, geodetic_of,
                                              geodetic_offset, ned_to_enu, ned_yaw_to_enu)


class CoordinatesTest(unittest.TestCase):
    def test_enu_to_ned_swaps_x_y_and_negates_z(self):
        self.assertEqual(enu_to_ned(1.0, 2.0, 3.0), (2.0, 1.0, -3.0))
        self.assertEqual(ned_to_enu(2.0, 1.0, -3.0), (1.0, 2.0, 3.0))

    def test_round_trip(self):
        for p in [(0.0, 0.0, 0.0), (-4.5, 7.25, 12.0), (1e3, -2e3, 0.5)]:
            self.assertEqual(ned_to_enu(*enu_to_ned(*p)), p)

    def test_cell_centres_by_cell_size(self):
        # 6-row map, 5 m cells (the thesis's): row 0 is the top line, so its centre is at y = (6 - 1 - 0 + 0.5) * 5
        self.assertEqual(cell_centre(0, 0, 6, 5.0), (2.5, 27.5))
        self.assertEqual(cell_centre(5, 3, 6, 5.0), (17.5, 2.5))
        self.assertEqual(cell_centre(2, 1, 6, 1.0, origin_x=10.0, origin_y=-3.0), (11.5, 0.5))

    def test_yaw_east_is_ninety_degrees_in_ned(self):
        self.assertAlmostEqual(enu_yaw_to_ned(0.0), math.pi / 2)   # facing east
        self.assertAlmostEqual(enu_yaw_to_ned(math.pi / 2), 0.0)   # facing north
        self.assertAlmostEqual(enu_yaw_to_ned(math.pi), -math.pi / 2)  # west
        for yaw in (-3.0, -1.0, 0.3, 2.9):
            self.assertAlmostEqual(ned_yaw_to_enu(enu_yaw_to_ned(yaw)), yaw)

    def test_local_frame_offset(self):
        frame = LocalFrame((10.0, 20.0, 0.0))
        # map (12, 25, 5) is (2, 5, 5) ENU from the EKF origin: NED (5, 2, -5)
        self.assertEqual(frame.map_to_local((12.0, 25.0, 5.0)), (5.0, 2.0, -5.0))
        self.assertEqual(frame.local_to_map((5.0, 2.0, -5.0)), (12.0, 25.0, 5.0))
        self.assertEqual(frame.local_to_map((0.0, 0.0, 0.0)), (10.0, 20.0, 0.0))

    def test_local_frame_rejects_bad_origins(self):
        for bad in [(0.0, float('nan'), 0.0), (0.0, 0.0), (1.0, 2.0, float('inf'))]:
            with self.assertRaises(ValueError):
                LocalFrame(bad)

    def test_geodetic_offset_on_the_equator(self):
        # On the equator the WGS84 surface is a circle of radius a = 6378137 m: the point at longitude 1 deg is
        # (a cos 1deg, a sin 1deg, 0) in ECEF, so from (0, 0, 0) it is east a sin(1deg) = 111313.839 m and
        # up a (cos(1deg) - 1) = -971.421 m, north 0.
        east, north, up = geodetic_offset((0.0, 1.0, 0.0), (0.0, 0.0, 0.0))
        self.assertAlmostEqual(east, 111313.839, places=2)
        self.assertAlmostEqual(north, 0.0, places=6)
        self.assertAlmostEqual(up, -971.421, places=2)

    def test_geodetic_altitude_is_up(self):
        east, north, up = geodetic_offset((44.4, 8.9, 25.0), (44.4, 8.9, 10.0))
        self.assertAlmostEqual(east, 0.0, places=6)
        self.assertAlmostEqual(north, 0.0, places=6)
        self.assertAlmostEqual(up, 15.0, places=6)

    def test_geodetic_round_trip(self):
        origin = (44.4056, 8.9463, 10.0)
        for offset in [(12.0, -30.0, 5.0), (250.0, 125.0, 0.0)]:
            back = geodetic_offset(geodetic_of(offset, origin), origin)
            for a, b in zip(back, offset):
                self.assertAlmostEqual(a, b, places=4)


    def test_target_limits(self):
        limits = TargetLimits({'x_min': 0.0, 'x_max': 6.0, 'y_min': 0.0, 'y_max': 6.0}, 0.5, 0.3, 10.0)
        self.assertEqual(limits.refusal((0.5, 5.5, 1.0)), '')
        self.assertEqual(limits.refusal((-0.5, 6.5, 0.3)), '')  # on the margin
        self.assertEqual(limits.refusal((6.6, 1.0, 1.0)), 'x = 6.60 outside [-0.50, 6.50]')
        self.assertEqual(limits.refusal((1.0, -0.51, 1.0)), 'y = -0.51 outside [-0.50, 6.50]')
        self.assertEqual(limits.refusal((1.0, 1.0, 0.1)), 'z = 0.10 outside [0.30, 10.00]')
        self.assertEqual(limits.refusal((1.0, float('nan'), 1.0)), 'not finite')


if __name__ == '__main__':
    unittest.main()
