// quadOffline: one robot of the offline network, flying the path kernelNode sends (thesis ch. 4 and 7).
#include "swarm_coverage/ros/offline_quad_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "quadOffline");
  return swarm_coverage::runNode<swarm_coverage::OfflineQuadNode>(swarm_coverage::positionalArguments(argc, argv));
}
