// bullet_sim as a nodelet (issue 11): BulletSimNode drives its own loop (it is the run's clock), so the nodelet
// gives it a callback queue of its own and runs BulletSimNode::run() in a thread of its own, as the executable's
// main() does; the thread ends when ROS shuts down (the run's end).
#include <ros/callback_queue.h>

#include <memory>
#include <pluginlib/class_list_macros.hpp>
#include <thread>

#include "swarm_coverage/ros/bullet_sim_node.h"
#include "swarm_coverage/ros/nodelets/node_nodelet.h"

namespace swarm_coverage {

/// The Bullet simulator of every vehicle, in a manager (parameters: BulletSimNode's).
class BulletSimNodelet : public nodelet::Nodelet {
 public:
  ~BulletSimNodelet() override {
    if (thread_.joinable()) {
      // Unloaded while the run goes on: without its clock the run cannot go on, so it ends the manager.
      if (ros::ok()) ros::requestShutdown();
      thread_.join();
    }
    if (node_) recordNodeletExit(node_->exitCode());
  }

 private:
  void onInit() override {
    constructNodeletNode(getName(), [this] {
      ros::NodeHandle node(getNodeHandle());
      node.setCallbackQueue(&queue_);
      node_ = std::make_unique<BulletSimNode>(node, getPrivateNodeHandle());
    });
    if (node_) thread_ = std::thread([this] { node_->run(); });
  }

  ros::CallbackQueue queue_;
  std::unique_ptr<BulletSimNode> node_;
  std::thread thread_;
};

}  // namespace swarm_coverage

PLUGINLIB_EXPORT_CLASS(swarm_coverage::BulletSimNodelet, nodelet::Nodelet)
