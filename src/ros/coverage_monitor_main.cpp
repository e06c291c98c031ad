// coverage_monitor: true counts, live coverage, the result JSON; ends the run.
#include "swarm_coverage/ros/coverage_monitor_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "coverage_monitor");
  return swarm_coverage::runNode<swarm_coverage::CoverageMonitorNode>();
}
