#include "swarm_coverage/ros/sim_report.h"

#include <ros/ros.h>

#include "swarm_coverage/FinishSim.h"

namespace swarm_coverage {

namespace {

/// How long a node ending a run waits for the simulator's FinishSim service [s wall].
constexpr double kServiceWait = 5.0;

}  // namespace

void addSimulatorToReport(const std::string& service, const OwnSimFigures& own, const char* node_name,
                          CoverageReport* report) {
  FinishSim finish;
  finish.response.kind = own.kind;
  finish.response.sim_time_s = own.sim_time_s;
  finish.response.wall_time_s = own.wall_time_s;
  finish.response.real_time_factor = own.wall_time_s > 0.0 ? own.sim_time_s / own.wall_time_s : 0.0;
  finish.response.collisions = 0;
  const bool asked = !service.empty() && ros::service::waitForService(service, ros::Duration(kServiceWait)) &&
                     ros::service::call(service, finish);
  if (!service.empty() && !asked) {
    ROS_ERROR("%s: the simulator's %s service did not answer", node_name, service.c_str());
    finish.response.error = "the simulator's " + service + " service did not answer";
  }
  report->has_sim = true;
  report->sim = SimFigures{finish.response.kind, finish.response.sim_time_s, finish.response.wall_time_s,
                           finish.response.real_time_factor, finish.response.collisions};
  for (RobotResult& robot : report->robots) {  // vehicle i flies robot i
    if (robot.id >= 0 && static_cast<std::size_t>(robot.id) < finish.response.energy_j.size())
      robot.energy_j = finish.response.energy_j[static_cast<std::size_t>(robot.id)];
  }
  if (service.empty()) return;
  if (asked) {
    report->has_images = true;
    report->images = finish.response.images;
  }
  report->images_error = finish.response.error;
}

}  // namespace swarm_coverage
