/// @file node_nodelet.h
/// The nodelet layout of the coverage network (issue 11): every node class of src/ros can also live in one
/// nodelet manager process, constructed with the nodelet's getNodeHandle() (topics, timers, services; the nodelet's
/// own single-threaded callback queue) and getPrivateNodeHandle() (its parameters, the same ~names as the
/// executable's). The executables stay as they are; these classes only host the same node objects.
///
/// Ending a run: a node that ends the run (the coverage monitor, kernelNode) sets its exit code and calls
/// ros::shutdown(), which ends the whole manager; the manager swarm_manager then exits with the first non-zero exit
/// code its nodelets reported (recordNodeletExit), as the node's own executable would. A bad parameter is logged
/// with ROS_FATAL, recorded as kExitBadParameter and ends the manager too (before anything is published).
#pragma once

#include <nodelet/nodelet.h>
#include <ros/ros.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "swarm_coverage/ros/node_params.h"

namespace swarm_coverage {

/// Records the exit code of a nodelet of this process; the first non-zero one is kept. Thread-safe.
void recordNodeletExit(int code);
/// The first non-zero code recorded so far, else 0: what swarm_manager returns.
int nodeletExitCode();

/// Runs `construct` (which builds the nodelet's node objects). On ParameterError: ROS_FATAL("NAME: what"),
/// recordNodeletExit(kExitBadParameter) and ros::shutdown(), as the node's executable exits with 2.
/// @return false after such an error.
bool constructNodeletNode(const std::string& nodelet_name, const std::function<void()>& construct);

/// A nodelet hosting one object of a node class of src/ros; makeNode() builds it from the nodelet's handles.
template <class Node>
class NodeNodelet : public nodelet::Nodelet {
 public:
  ~NodeNodelet() override {
    if (node_) recordNodeletExit(node_->exitCode());
  }

 protected:
  virtual std::unique_ptr<Node> makeNode() = 0;

 private:
  void onInit() override {
    constructNodeletNode(getName(), [this] { node_ = makeNode(); });
  }

  std::unique_ptr<Node> node_;
};

/// The NodeNodelet of a node class constructed as Node(node_handle, private_node_handle).
template <class Node>
class PlainNodeNodelet : public NodeNodelet<Node> {
 protected:
  std::unique_ptr<Node> makeNode() override {
    return std::make_unique<Node>(this->getNodeHandle(), this->getPrivateNodeHandle());
  }
};

/// `value` as text that parses back to the same double (a positional argument).
std::string exactText(double value);

}  // namespace swarm_coverage
