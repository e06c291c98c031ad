// The nodelets of the coverage network (issue 11; node_nodelet.h): one per node executable, with the same
// parameters, plus the swarm hosts OnlineQuads / OfflineQuads (every robot of a run in one nodelet) and
// KinematicVehicles. Types and descriptions: nodelet_plugins.xml.
#include <boost/make_shared.hpp>
#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/Int32.h>

#include "swarm_coverage/SwarmPoses.h"
#include "swarm_coverage/SwarmTargets.h"
#include "swarm_coverage/ros/coverage_monitor_node.h"
#include "swarm_coverage/ros/kernel_node.h"
#include "swarm_coverage/ros/kinematic_vehicle_node.h"
#include "swarm_coverage/ros/kinematic_vehicles_node.h"
#include "swarm_coverage/ros/nodelets/node_nodelet.h"
#include "swarm_coverage/ros/offline_quad_node.h"
#include "swarm_coverage/ros/online_quad_node.h"
#include "swarm_coverage/ros/sim_clock_node.h"
#include "swarm_coverage/ros/topic_names.h"

namespace swarm_coverage {

using CoverageMonitorNodelet = PlainNodeNodelet<CoverageMonitorNode>;
using SimClockNodelet = PlainNodeNodelet<SimClockNode>;
using KinematicVehicleNodelet = PlainNodeNodelet<KinematicVehicleNode>;
using KinematicVehiclesNodelet = PlainNodeNodelet<KinematicVehiclesNode>;

/// kernelNode; positional arguments `MAP ROBOTS` (Table 7.1) from the nodelet's argv, as for the executable.
class KernelNodelet : public NodeNodelet<KernelNode> {
 protected:
  std::unique_ptr<KernelNode> makeNode() override {
    return std::make_unique<KernelNode>(getNodeHandle(), getPrivateNodeHandle(), getMyArgv());
  }
};

/// quadOffline; positional arguments `ROBOT_ID Z CONTROL_MODE` from the nodelet's argv.
class OfflineQuadNodelet : public NodeNodelet<OfflineQuadNode> {
 protected:
  std::unique_ptr<OfflineQuadNode> makeNode() override {
    return std::make_unique<OfflineQuadNode>(getNodeHandle(), getPrivateNodeHandle(), getMyArgv());
  }
};

/// One online robot running `algorithm`; positional arguments `ROBOT_ID MAP Z CONTROL_MODE START_VERTEX MIN_VISITS`.
class OnlineQuadNodelet : public NodeNodelet<OnlineQuadNode> {
 public:
  explicit OnlineQuadNodelet(const char* algorithm) : algorithm_(algorithm) {}

 protected:
  std::unique_ptr<OnlineQuadNode> makeNode() override {
    return std::make_unique<OnlineQuadNode>(getNodeHandle(), getPrivateNodeHandle(), algorithm_, getMyArgv());
  }

 private:
  const char* algorithm_;
};

/// quadNodeCount, quadLRTA, quadEdgeCount, quadPatrolGRAPH (thesis ch. 7).
class QuadNodeCountNodelet : public OnlineQuadNodelet {
 public:
  QuadNodeCountNodelet() : OnlineQuadNodelet("nc") {}
};
class QuadLRTANodelet : public OnlineQuadNodelet {
 public:
  QuadLRTANodelet() : OnlineQuadNodelet("lrta") {}
};
class QuadEdgeCountNodelet : public OnlineQuadNodelet {
 public:
  QuadEdgeCountNodelet() : OnlineQuadNodelet("ec") {}
};
class QuadPatrolGRAPHNodelet : public OnlineQuadNodelet {
 public:
  QuadPatrolGRAPHNodelet() : OnlineQuadNodelet("pg") {}
};

/// Reads the private parameters every swarm host needs: ~robots (>= 1), ~map, ~z and ~z_step [m] (robot i flies at
/// z + i * z_step, as the launch files compute it for the executables).
struct SwarmHostParams {
  int robots = 1;
  std::string map_file;
  double z = 1.0;
  double z_step = 0.5;

  static SwarmHostParams read(const ParameterReader& params) {
    SwarmHostParams p;
    p.robots = params.requiredInt("robots");
    p.map_file = params.requiredString("map");
    p.z = params.optionalDouble("z", p.z);
    p.z_step = params.optionalDouble("z_step", p.z_step);
    if (p.robots < 1) throw ParameterError("parameter ~robots must be at least 1, not " + std::to_string(p.robots));
    return p;
  }
  double height(int robot) const { return z + robot * z_step; }
};

/// A swarm host's answer to one SwarmPoses message (~swarm_poses): each robot of `quads` (robot i at index i) gets
/// its pose through answerPose(), and every answer it gives goes into one SwarmTargets message on `targets_pub`
/// (none when no robot answered). Entries of other ids are skipped; a malformed message is logged and ignored.
template <class Quad>
void answerSwarmPoses(const std::string& host, const SwarmPoses& poses, const std::vector<std::unique_ptr<Quad>>& quads,
                      const ros::Publisher& targets_pub) {
  if (poses.robots.size() != poses.poses.size()) {
    ROS_WARN_THROTTLE(1.0, "%s: ignoring a %s message with %zu robots and %zu poses", host.c_str(), kSwarmPosesTopic,
                      poses.robots.size(), poses.poses.size());
    return;
  }
  auto targets = boost::make_shared<SwarmTargets>();
  targets->robots.reserve(poses.robots.size());
  targets->targets.reserve(poses.robots.size());
  geometry_msgs::PoseStamped pose;
  pose.header = poses.header;
  geometry_msgs::PoseStamped target;
  for (std::size_t k = 0; k < poses.robots.size(); ++k) {
    const int robot = poses.robots[k];
    if (robot < 0 || robot >= static_cast<int>(quads.size())) continue;  // not one of this host's robots
    if (!quads[static_cast<std::size_t>(robot)]) continue;                 // killed (~kill_robot)
    pose.pose = poses.poses[k];
    if (!quads[static_cast<std::size_t>(robot)]->answerPose(pose, &target)) continue;
    if (targets->robots.empty()) targets->header = target.header;
    targets->robots.push_back(robot);
    targets->targets.push_back(target.pose);
  }
  if (!targets->robots.empty()) targets_pub.publish(targets);
}

/// Fault injection of the swarm hosts (issue 11): a message i on `~kill_robot` (std_msgs/Int32) makes robot i die
/// as a crashed process would: its node object is destroyed at once, so its publications, subscriptions and timers
/// end and it sends nothing more (no report, no goodbye). Its vehicle flies on (as a killed quad process leaves its
/// vehicle process). Robots outside 0..robots-1 or already killed are named in a warning and ignored.
template <typename Quad>
ros::Subscriber subscribeRobotKiller(ros::NodeHandle private_node, const std::string& host,
                                     std::vector<std::unique_ptr<Quad>>* quads) {
  return private_node.subscribe<std_msgs::Int32>(
      "kill_robot", 10, [host, quads](const std_msgs::Int32::ConstPtr& message) {
        const int robot = message->data;
        if (robot < 0 || robot >= static_cast<int>(quads->size()) || !(*quads)[static_cast<std::size_t>(robot)]) {
          ROS_WARN("%s: kill_robot %d: no such live robot (0..%zu)", host.c_str(), robot, quads->size() - 1);
          return;
        }
        ROS_WARN("%s: kill_robot: robot %d dies now (fault injection)", host.c_str(), robot);
        (*quads)[static_cast<std::size_t>(robot)].reset();
      });
}

/// Every online robot of a run in one nodelet (online.launch's nodelet layout): robots 0..~robots-1, each an
/// OnlineQuadNode with the host's private parameters (those of a quad node: ~starts, ~min_visits, ~seed,
/// ~control_mode, ...) and its own id and height as positional arguments, plus ~algorithm (nc | lrta | ec | pg) and
/// ~swarm_poses (false: each robot subscribes quad_<i>/pose and answers on quad_<i>/target; true, with bullet_sim:
/// the host subscribes `swarm_poses` (SwarmPoses), hands each robot its pose and answers the whole step with one
/// `swarm_targets` message (SwarmTargets): one callback and one message per step instead of N each, issue 11 item 5).
/// All robots share the nodelet's single-threaded callback queue, so their callbacks never run at the same time
/// (which also makes `~kill_robot`, subscribeRobotKiller, safe: no callback of the robot runs while it dies).
class OnlineQuadsNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    constructNodeletNode(getName(), [this] {
      const ParameterReader params(getPrivateNodeHandle());
      const SwarmHostParams host = SwarmHostParams::read(params);
      const std::string algorithm = params.requiredString("algorithm");
      const bool swarm_poses = params.optionalBool("swarm_poses", false);
      const auto feed = swarm_poses ? PoseFeed::kHost : PoseFeed::kOwnTopics;
      for (int i = 0; i < host.robots; ++i)
        quads_.push_back(std::make_unique<OnlineQuadNode>(
            getNodeHandle(), getPrivateNodeHandle(), algorithm,
            std::vector<std::string>{std::to_string(i), host.map_file, exactText(host.height(i))}, feed));
      if (swarm_poses) {
        ros::NodeHandle node = getNodeHandle();
        targets_pub_ = node.advertise<SwarmTargets>(kSwarmTargetsTopic, 10);
        poses_sub_ = node.subscribe(kSwarmPosesTopic, 10, &OnlineQuadsNodelet::onSwarmPoses, this,
                                    ros::TransportHints().tcpNoDelay());
      }
      kill_sub_ = subscribeRobotKiller(getPrivateNodeHandle(), getName(), &quads_);
      NODELET_INFO("%s: %d %s robots%s", getName().c_str(), host.robots, algorithm.c_str(),
                   swarm_poses ? ", poses and targets batched (swarm_poses, swarm_targets)" : "");
    });
  }

  void onSwarmPoses(const SwarmPoses& poses) { answerSwarmPoses(getName(), poses, quads_, targets_pub_); }

  std::vector<std::unique_ptr<OnlineQuadNode>> quads_;
  ros::Publisher targets_pub_;
  ros::Subscriber poses_sub_;
  ros::Subscriber kill_sub_;
};

/// Every offline robot of a run in one nodelet (offline.launch's nodelet layout): robots 0..~robots-1, each an
/// OfflineQuadNode with the host's private parameters (~map, ~control_mode, ...) and its id and height, plus
/// ~swarm_poses (as OnlineQuads': true, with bullet_sim, the poses come from `swarm_poses` and the answers go out in
/// one `swarm_targets` message; a robot without a command yet stays silent, as on its own topic); `~kill_robot` as
/// in subscribeRobotKiller.
class OfflineQuadsNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    constructNodeletNode(getName(), [this] {
      const ParameterReader params(getPrivateNodeHandle());
      const SwarmHostParams host = SwarmHostParams::read(params);
      const bool swarm_poses = params.optionalBool("swarm_poses", false);
      const auto feed = swarm_poses ? PoseFeed::kHost : PoseFeed::kOwnTopics;
      for (int i = 0; i < host.robots; ++i)
        quads_.push_back(std::make_unique<OfflineQuadNode>(
            getNodeHandle(), getPrivateNodeHandle(),
            std::vector<std::string>{std::to_string(i), exactText(host.height(i))}, feed));
      if (swarm_poses) {
        ros::NodeHandle node = getNodeHandle();
        targets_pub_ = node.advertise<SwarmTargets>(kSwarmTargetsTopic, 10);
        poses_sub_ = node.subscribe(kSwarmPosesTopic, 10, &OfflineQuadsNodelet::onSwarmPoses, this,
                                    ros::TransportHints().tcpNoDelay());
      }
      kill_sub_ = subscribeRobotKiller(getPrivateNodeHandle(), getName(), &quads_);
      NODELET_INFO("%s: %d offline robots%s", getName().c_str(), host.robots,
                   swarm_poses ? ", poses and targets batched (swarm_poses, swarm_targets)" : "");
    });
  }

  void onSwarmPoses(const SwarmPoses& poses) { answerSwarmPoses(getName(), poses, quads_, targets_pub_); }

  std::vector<std::unique_ptr<OfflineQuadNode>> quads_;
  ros::Publisher targets_pub_;
  ros::Subscriber poses_sub_;
  ros::Subscriber kill_sub_;
};

}  // namespace swarm_coverage

PLUGINLIB_EXPORT_CLASS(swarm_coverage::CoverageMonitorNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::KernelNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::SimClockNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::KinematicVehicleNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::KinematicVehiclesNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::OfflineQuadNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::QuadNodeCountNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::QuadLRTANodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::QuadEdgeCountNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::QuadPatrolGRAPHNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::OnlineQuadsNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(swarm_coverage::OfflineQuadsNodelet, nodelet::Nodelet)
