// kinematic_vehicles: every vehicle stand-in of a sim:=kinematic run in one node (issue 11).
#include "swarm_coverage/ros/kinematic_vehicles_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "kinematic_vehicles");
  return swarm_coverage::runNode<swarm_coverage::KinematicVehiclesNode>();
}
