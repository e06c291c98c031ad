#include "swarm_coverage/ros/nodelets/node_nodelet.h"

#include <iomanip>
#include <limits>
#include <mutex>
#include <sstream>

namespace swarm_coverage {

namespace {

std::mutex exit_mutex;
int exit_code = 0;

}  // namespace

void recordNodeletExit(int code) {
  std::lock_guard<std::mutex> lock(exit_mutex);
  if (exit_code == 0) exit_code = code;
}

int nodeletExitCode() {
  std::lock_guard<std::mutex> lock(exit_mutex);
  return exit_code;
}

bool constructNodeletNode(const std::string& nodelet_name, const std::function<void()>& construct) {
  try {
    construct();
    return true;
  } catch (const ParameterError& e) {
    ROS_FATAL("%s: %s", nodelet_name.c_str(), e.what());
    recordNodeletExit(kExitBadParameter);
    ros::shutdown();
    return false;
  }
}

std::string exactText(double value) {
  std::ostringstream text;
  text << std::setprecision(std::numeric_limits<double>::max_digits10) << value;
  return text.str();
}

}  // namespace swarm_coverage
