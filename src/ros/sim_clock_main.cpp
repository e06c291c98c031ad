// sim_clock: /clock faster than real time.
#include "swarm_coverage/ros/sim_clock_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_clock");
  return swarm_coverage::runNode<swarm_coverage::SimClockNode>();
}
