// kinematic_vehicle: the fast vehicle stand-in (sim:=kinematic).
#include "swarm_coverage/ros/kinematic_vehicle_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "kinematic_vehicle");
  return swarm_coverage::runNode<swarm_coverage::KinematicVehicleNode>();
}
