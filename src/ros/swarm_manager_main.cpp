// swarm_manager: the nodelet manager of a run (issue 11). Loads the nodelets listed in ~nodelets itself (no
// `nodelet load` client process per nodelet), offers the standard manager services under its name
// (load_nodelet, unload_nodelet, list: `nodelet load TYPE /swarm_manager` works), spins until ROS shuts down (a
// nodelet that ends the run calls ros::shutdown()), unloads every nodelet and exits with the first non-zero exit
// code a nodelet recorded (node_nodelet.h): 0 for a complete run, the coverage monitor's or kernelNode's code
// otherwise, 2 for a bad parameter (also a bad ~nodelets entry or an unknown type).
//
// Parameters: ~nodelets (text, "NAME=TYPE NAME=TYPE ...", loaded in that order; each nodelet reads its private
// parameters under /NAME), ~num_worker_threads (the nodelet callback threads, nodelet's own parameter).
#include <nodelet/loader.h>
#include <ros/ros.h>

#include <sstream>
#include <string>

#include "swarm_coverage/ros/node_params.h"
#include "swarm_coverage/ros/nodelets/node_nodelet.h"

namespace {

/// Loads every NAME=TYPE entry of `list`. @throw swarm_coverage::ParameterError for a malformed entry or a failed load.
void loadNodelets(nodelet::Loader* loader, const std::string& list) {
  std::istringstream entries(list);
  std::string entry;
  while (entries >> entry) {
    const std::size_t equals = entry.find('=');
    if (equals == 0 || equals == std::string::npos || equals + 1 == entry.size())
      throw swarm_coverage::ParameterError("parameter ~nodelets: entry '" + entry + "' is not NAME=TYPE");
    const std::string name = ros::names::resolve(entry.substr(0, equals));
    const std::string type = entry.substr(equals + 1);
    if (!loader->load(name, type, nodelet::M_string(), nodelet::V_string()))
      throw swarm_coverage::ParameterError("parameter ~nodelets: cannot load " + name + " of type " + type);
    if (!ros::ok()) return;  // that nodelet refused its parameters and ended the run
  }
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "swarm_manager");
  ros::NodeHandle private_node("~");  // alive while a FATAL message is printed (as runNode)
  nodelet::Loader loader(private_node);
  try {
    loadNodelets(&loader, swarm_coverage::ParameterReader(private_node).optionalString("nodelets", ""));
  } catch (const swarm_coverage::ParameterError& e) {
    ROS_FATAL("%s", e.what());
    swarm_coverage::recordNodeletExit(swarm_coverage::kExitBadParameter);
    ros::shutdown();
  }
  ros::spin();
  loader.clear();
  return swarm_coverage::nodeletExitCode();
}
