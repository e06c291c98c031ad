#include "swarm_coverage/ros/offline_network.h"

namespace swarm_coverage {

QuadCtrlSignal makeCtrlSignal(std::uint8_t command, int robot, std::uint32_t plan_id, const Path& path,
                              const ros::Time& stamp) {
  QuadCtrlSignal signal;
  signal.header.stamp = stamp;
  signal.command = command;
  signal.robot = robot;
  signal.plan_id = plan_id;
  signal.path.assign(path.begin(), path.end());
  return signal;
}

PathCompleted makePathCompleted(int robot, std::uint32_t plan_id, std::uint8_t status, const ros::Time& stamp) {
  PathCompleted report;
  report.header.stamp = stamp;
  report.robot = robot;
  report.plan_id = plan_id;
  report.status = status;
  return report;
}

const char* commandName(std::uint8_t command) {
  switch (command) {
    case QuadCtrlSignal::START:
      return "START";
    case QuadCtrlSignal::STOP:
      return "STOP";
    case QuadCtrlSignal::REPLAN:
      return "REPLAN";
    case QuadCtrlSignal::HOLD:
      return "HOLD";
    case QuadCtrlSignal::RESUME:
      return "RESUME";
    case QuadCtrlSignal::RETURN:
      return "RETURN";
    case QuadCtrlSignal::LAND:
      return "LAND";
    default:
      return "unknown command";
  }
}

}  // namespace swarm_coverage
