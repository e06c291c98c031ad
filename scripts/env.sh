# Sourced by the scripts: the environment every build and run uses (see docs: ../shared toolchain traps).
# ROS 1 lives in Debian's /usr/bin/python3; a pyenv python3 earlier on PATH breaks catkin.
export PATH=/usr/bin:$PATH
SWARM_COVERAGE_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SWARM_COVERAGE_BUILD="${SWARM_COVERAGE_BUILD:-$SWARM_COVERAGE_ROOT/build}"
export ROS_HOME="$SWARM_COVERAGE_BUILD/ros_home"
export ROS_LOG_DIR="$ROS_HOME/log"
# The field bridge's pinned PyPI packages (scripts/install-deps) and MAVLink 2 for pymavlink (docs/field.md).
PYMAVLINK_VERSION=2.4.50
case ":${PYTHONPATH:-}:" in
  *":$SWARM_COVERAGE_BUILD/pydeps:"*) ;;
  *) export PYTHONPATH="$SWARM_COVERAGE_BUILD/pydeps${PYTHONPATH:+:$PYTHONPATH}" ;;
esac
export MAVLINK20=1

# Argument handling shared by the scripts (their header comment, from line 2 to the first line that is not a
# comment, is their usage text).
# usage: prints the calling script's header comment without the leading "# ".
usage() {
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
}
# arg_error MESSAGE...: prints "error: MESSAGE" and a pointer to --help on stderr, exits 2.
arg_error() {
  echo "error: $*" >&2
  echo "(run $0 --help for the usage)" >&2
  exit 2
}
