// quadNodeCount: one robot of the online network running algorithm "nc" (thesis ch. 3 and 7).
#include "swarm_coverage/ros/online_quad_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "quadNodeCount");
  return swarm_coverage::runOnlineQuadNode("nc", argc, argv);
}
