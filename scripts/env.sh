# Sourced by the scripts: the environment every build and run uses (see docs: ../shared toolchain traps).
# ROS 1 lives in Debian's /usr/bin/python3; a pyenv python3 earlier on PATH breaks catkin.
export PATH=/usr/bin:$PATH
SWARM_COVERAGE_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
SWARM_COVERAGE_BUILD="${SWARM_COVERAGE_BUILD:-$SWARM_COVERAGE_ROOT/build}"
export ROS_HOME="$SWARM_COVERAGE_BUILD/ros_home"
export ROS_LOG_DIR="$ROS_HOME/log"
