"""The one place that imports pymavlink (2.4.50, MAVLink 2). MAVLINK20 must be set before pymavlink is imported,
or it frames MAVLink 1."""
import os
import sys

os.environ.setdefault('MAVLINK20', '1')


def _add_build_pydeps():
    """scripts/install-deps puts pymavlink in BUILD/pydeps, beside the devel space BUILD/devel. scripts/env.sh puts
    it on PYTHONPATH, but catkin's cached environment (ctest, rostest) replaces PYTHONPATH: find it from the devel
    space on CMAKE_PREFIX_PATH then."""
    for prefix in os.environ.get('CMAKE_PREFIX_PATH', '').split(os.pathsep):
        candidate = os.path.join(os.path.dirname(prefix.rstrip('/')), 'pydeps')
        if prefix and os.path.isdir(os.path.join(candidate, 'pymavlink')) and candidate not in sys.path:
            sys.path.append(candidate)
            return


try:
    import pymavlink  # noqa: F401
except ImportError:
    _add_build_pydeps()
try:
    from pymavlink import mavutil  # noqa: E402
    from pymavlink.dialects.v20 import common as mavlink2  # noqa: E402
except ImportError as error:  # pragma: no cover - environment problem, reported clearly
    raise ImportError('pymavlink 2.4.50 is missing (%s): run scripts/install-deps, which installs it into '
                      'build/pydeps, and put that folder on PYTHONPATH (scripts/env.sh does)' % error)

if os.environ.get('MAVLINK20') != '1':
    raise ImportError('MAVLINK20=%r: the field layer speaks MAVLink 2 only (set MAVLINK20=1)'
                      % os.environ.get('MAVLINK20'))

__all__ = ['mavutil', 'mavlink2', 'new_parser', 'MAV_RESULT_NAMES']

MAV_RESULT_NAMES = {value: entry.name for value, entry in mavlink2.enums['MAV_RESULT'].items()}


def new_parser(source_system=0, source_component=0, sink=None):
    """A MAVLink 2 framer/parser of pymavlink that never raises on bad input (robust_parsing: bad bytes come
    back as BAD_DATA messages). `sink` is the object whose write(bytes) sends framed messages."""
    parser = mavlink2.MAVLink(sink, srcSystem=source_system, srcComponent=source_component)
    parser.robust_parsing = True
    return parser
