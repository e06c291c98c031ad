/// @file node_params.h
/// Reading and checking the private parameters of the coverage nodes, once, into their Params structs; and
/// the tiny runner every node main() uses. A missing or bad parameter is a ParameterError: the runner logs it
/// with ROS_FATAL and the node exits with kExitBadParameter, before it publishes anything.
#pragma once

#include <ros/node_handle.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarm_coverage/core/coverage_problem.h"
#include "swarm_coverage/core/grid_map.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/ros/run_lifecycle.h"
#include "swarm_coverage/sim/waypoint_planner.h"

namespace swarm_coverage {

/// Exit code of a node whose parameters are missing or wrong (as the `coverage` CLI's "bad input").
constexpr int kExitBadParameter = 2;

/// A missing or malformed node parameter; what() names it and says what is wrong.
class ParameterError : public std::runtime_error {
 public:
  explicit ParameterError(const std::string& what) : std::runtime_error(what) {}
};

/// Typed access to a node's private parameters (`~name`). Messages name the parameter with its `~`.
class ParameterReader {
 public:
  explicit ParameterReader(const ros::NodeHandle& private_node) : node_(private_node) {}

  bool has(const std::string& name) const { return node_.hasParam(name); }

  /// @throw ParameterError when missing or not of the type (a double also accepts an integer value, a
  /// string also an integer or a double, which roslaunch infers from text such as "0").
  int requiredInt(const std::string& name) const;
  double requiredDouble(const std::string& name) const;
  std::string requiredString(const std::string& name) const;

  /// The value, or `fallback` when missing. @throw ParameterError when present with the wrong type.
  int optionalInt(const std::string& name, int fallback) const;
  double optionalDouble(const std::string& name, double fallback) const;
  std::string optionalString(const std::string& name, const std::string& fallback) const;
  bool optionalBool(const std::string& name, bool fallback) const;

 private:
  const ros::NodeHandle& node_;
};

/// Parses a comma list of vertex ids ("3,10,17"; spaces around ids allowed) with the core parser
/// (vertex_list.h); an empty or all-blank text gives no ids. `name` names the parameter in errors ("~starts").
/// @throw ParameterError for an empty element or an element that is not a vertex id.
std::vector<VertexId> parseVertexList(const std::string& name, const std::string& text);

/// The start vertex of each of `robots` robots from the text of `~starts`: empty -> every robot at the first
/// free cell in id order (interfaces.md's default); one id -> every robot there; otherwise exactly `robots` ids
/// (core expandStarts, the rule the CLI's --starts follows too).
/// @throw ParameterError for robots < 1, a wrong count, or a start outside the grid or on an obstacle (says which).
std::vector<VertexId> resolveStarts(const NavigationGraph& graph, const std::string& starts_text, int robots);

/// The map, graph and starts every coverage node of one run agrees on: core loadCoverageProblem with the
/// starts of `~starts` (as resolveStarts), its refusals worded for the node parameters. With
/// `allow_unreachable` the unreachable cells are blocked (interfaces.md, "Unreachable cells"), else refused.
/// @throw ParameterError for a bad map, bad starts, robots < 1, or unreachable cells when not allowed.
CoverageProblem loadCoverageProblemParameters(const std::string& map_file, const std::string& starts_text, int robots,
                                              bool allow_unreachable);

/// loadMap(path) with a MapFormatError turned into ParameterError("~map: FILE:LINE: reason").
GridMap loadMapParameter(const std::string& path);

/// "sim" -> ControlMode::kSim, "field" -> ControlMode::kField. @throw ParameterError otherwise.
ControlMode parseControlMode(const std::string& text);

/// Range checks of a number parameter `~name`: finite and > 0 / >= 0. The message is "parameter ~NAME must be
/// positive UNIT" / "... must be >= 0 UNIT" (`unit` e.g. "[s]"; empty: none). @throw ParameterError otherwise.
void requirePositive(double value, const std::string& name, const std::string& unit = "");
void requireNonNegative(double value, const std::string& name, const std::string& unit = "");

/// One of the thesis's positional arguments (Table 7.1) as an integer / a number; `what` names it in the
/// message (e.g. "1 (robot id)"). @throw ParameterError when `text` is not entirely one.
int parsePositionalInt(const std::string& what, const std::string& text);
double parsePositionalDouble(const std::string& what, const std::string& text);

/// The program arguments after ros::init() (which removes the `name:=value` remappings), without argv[0].
std::vector<std::string> positionalArguments(int argc, char** argv);

/// Builds a Node from the private NodeHandle `~` (plus `args`) and spins until ros::shutdown().
/// Returns kExitBadParameter after ROS_FATAL(what()) when the constructor throws ParameterError, and
/// node.exitCode() after spinning. Every node main() is `ros::init(...); return runNode<FooNode>(...);`.
/// (The NodeHandle lives until the end: when the last one dies, roscpp shuts down, rosconsole too, and the
/// ROS_FATAL message would be lost.)
template <class Node, class... Args>
int runNode(Args&&... args) {
  ros::NodeHandle private_node("~");
  installInterruptDeadline();  // after the first NodeHandle: ros::start() installs roscpp's own handler
  std::unique_ptr<Node> node;
  try {
    node = std::make_unique<Node>(private_node, std::forward<Args>(args)...);
  } catch (const ParameterError& e) {
    ROS_FATAL("%s", e.what());
    return kExitBadParameter;
  }
  ros::spin();
  return node->exitCode();
}

}  // namespace swarm_coverage
