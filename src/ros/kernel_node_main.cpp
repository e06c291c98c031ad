// kernelNode: the central node of the offline network; plans, commands the robots, waits for their completions
// and writes the report (thesis ch. 4 and 7).
#include "swarm_coverage/ros/kernel_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "kernelNode");
  return swarm_coverage::runNode<swarm_coverage::KernelNode>(swarm_coverage::positionalArguments(argc, argv));
}
