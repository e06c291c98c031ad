// bullet_sim: the Bullet multirotor simulator of every vehicle of a run, and its /clock (sim:=bullet).
#include "swarm_coverage/ros/bullet_sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "bullet_sim");
  ros::NodeHandle private_node("~");  // alive while the FATAL message is printed (as runNode)
  std::unique_ptr<swarm_coverage::BulletSimNode> node;
  try {
    node = std::make_unique<swarm_coverage::BulletSimNode>(private_node);
  } catch (const swarm_coverage::ParameterError& e) {
    ROS_FATAL("%s", e.what());
    return swarm_coverage::kExitBadParameter;
  }
  node->run();
  return node->exitCode();
}
