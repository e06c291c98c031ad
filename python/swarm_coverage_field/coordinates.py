"""Coordinate frames of the field layer (issue 12, docs/field.md "Frames").

- map frame: the coverage nodes' frame, ROS ENU (x east, y north, z up) [m]; cell (row r, column c) of an
  H-row map with cell size s has its centre at (x0 + (c + 0.5) s, y0 + (H - 1 - r + 0.5) s) (GridMap).
- vehicle local frame: the autopilot's LOCAL_NED (x north, y east, z down) [m], whose origin is the vehicle's own
  EKF origin. Its position in the map frame is the vehicle's origin offset (ENU), given directly or computed from a
  geodetic home and one shared geodetic map origin with pymap3d (no ellipsoid maths here).
"""
import math

import pymap3d


def enu_to_ned(x, y, z):
    """ROS ENU (x, y, z) -> MAVLink NED (y, x, -z)."""
    return (y, x, -z)


def ned_to_enu(north, east, down):
    """MAVLink NED (n, e, d) -> ROS ENU (e, n, -d)."""
    return (east, north, -down)


def wrap_angle(angle):
    """Angle in [-pi, pi) [rad]."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def enu_yaw_to_ned(yaw_enu):
    """Heading from east, counter-clockwise (ROS) -> heading from north, clockwise (MAVLink) [rad]."""
    return wrap_angle(math.pi / 2.0 - yaw_enu)


def ned_yaw_to_enu(yaw_ned):
    """Inverse of enu_yaw_to_ned [rad]."""
    return wrap_angle(math.pi / 2.0 - yaw_ned)


def cell_centre(row, col, height, cell_size, origin_x=0.0, origin_y=0.0):
    """Map-frame centre (x, y) [m] of cell (row, col) of a map `height` rows high (row 0 is the first map line)."""
    return (origin_x + (col + 0.5) * cell_size, origin_y + (height - 1 - row + 0.5) * cell_size)


def geodetic_offset(home, map_origin):
    """ENU offset [m] of geodetic point `home` (lat [deg], lon [deg], alt [m]) from `map_origin` (same), on the
    WGS84 ellipsoid through pymap3d.geodetic2enu."""
    east, north, up = pymap3d.geodetic2enu(home[0], home[1], home[2], map_origin[0], map_origin[1], map_origin[2])
    return (float(east), float(north), float(up))


def geodetic_of(offset_enu, map_origin):
    """Geodetic (lat, lon, alt) of the map-frame point `offset_enu` [m] (pymap3d.enu2geodetic)."""
    lat, lon, alt = pymap3d.enu2geodetic(offset_enu[0], offset_enu[1], offset_enu[2], map_origin[0], map_origin[1],
                                         map_origin[2])
    return (float(lat), float(lon), float(alt))


class LocalFrame(object):
    """One vehicle's local NED frame placed in the map frame by its origin offset (ENU, [m])."""

    def __init__(self, origin_enu):
        if len(origin_enu) != 3 or not all(math.isfinite(v) for v in origin_enu):
            raise ValueError('origin must be three finite numbers [m], not %r' % (origin_enu,))
        self.origin = tuple(float(v) for v in origin_enu)

    def map_to_local(self, point_enu):
        """Map-frame ENU point [m] -> the vehicle's LOCAL_NED [m]."""
        return enu_to_ned(*(p - o for p, o in zip(point_enu, self.origin)))

    def local_to_map(self, point_ned):
        """The vehicle's LOCAL_NED point [m] -> map-frame ENU [m]."""
        return tuple(p + o for p, o in zip(ned_to_enu(*point_ned), self.origin))


class TargetLimits(object):
    """Where a quad_<i>/target may lie (map frame [m]): inside the map's bounds widened by `margin`, and between
    `min_height` and `max_height`. `bounds`: {'x_min':, 'x_max':, 'y_min':, 'y_max':} as field_map_info gives it."""

    def __init__(self, bounds, margin, min_height, max_height):
        self.x = (bounds['x_min'] - margin, bounds['x_max'] + margin)
        self.y = (bounds['y_min'] - margin, bounds['y_max'] + margin)
        self.z = (min_height, max_height)

    def refusal(self, point):
        """'' when `point` (x, y, z) is allowed, else why not."""
        if not all(math.isfinite(v) for v in point):
            return 'not finite'
        for value, (low, high), axis in zip(point, (self.x, self.y, self.z), 'xyz'):
            if not low <= value <= high:
                return '%s = %.2f outside [%.2f, %.2f]' % (axis, value, low, high)
        return ''
