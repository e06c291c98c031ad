#include "swarm_coverage/ros/sim_report.h"

#include <ros/ros.h>

#include "swarm_coverage/FinishSim.h"
#include "swarm_coverage/core/json_writer.h"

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
  JsonWriter sim;
  sim.beginObject();
  sim.key("kind");
  sim.value(finish.response.kind);
  sim.key("sim_time_s");
  sim.value(finish.response.sim_time_s);
  sim.key("wall_time_s");
  sim.value(finish.response.wall_time_s);
  sim.key("real_time_factor");
  sim.value(finish.response.real_time_factor);
  sim.key("collisions");
  sim.value(finish.response.collisions);
  sim.endObject();
  report->extra.emplace_back("sim", sim.str());
  if (service.empty()) return;
  if (asked) {
    JsonWriter images;
    images.beginArray();
    for (const std::string& path : finish.response.images) images.value(path);
    images.endArray();
    report->extra.emplace_back("images", images.str());
  }
  if (!finish.response.error.empty()) report->extra.emplace_back("images_error", jsonQuote(finish.response.error));
}

}  // namespace swarm_coverage
