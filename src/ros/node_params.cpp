#include "swarm_coverage/ros/node_params.h"

#include <XmlRpcValue.h>

#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>

#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/vertex_list.h"

namespace swarm_coverage {

namespace {

XmlRpc::XmlRpcValue fetch(const ros::NodeHandle& node, const std::string& name) {
  XmlRpc::XmlRpcValue value;
  if (!node.getParam(name, value)) throw ParameterError("missing required parameter ~" + name);
  return value;
}

[[noreturn]] void wrongType(const std::string& name, const char* expected) {
  throw ParameterError("parameter ~" + name + " must be " + expected);
}

int asInt(XmlRpc::XmlRpcValue& value, const std::string& name) {
  if (value.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(value);
  if (value.getType() == XmlRpc::XmlRpcValue::TypeString) {  // e.g. type="str" in a launch file
    const std::string text = static_cast<std::string>(value);
    std::size_t used = 0;
    try {
      const int parsed = std::stoi(text, &used);
      if (used == text.size()) return parsed;
    } catch (const std::exception&) {
    }
  }
  wrongType(name, "an integer");
}

double asDouble(XmlRpc::XmlRpcValue& value, const std::string& name) {
  if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble) return static_cast<double>(value);
  if (value.getType() == XmlRpc::XmlRpcValue::TypeInt) return static_cast<int>(value);
  wrongType(name, "a number");
}

std::string asString(XmlRpc::XmlRpcValue& value, const std::string& name) {
  switch (value.getType()) {
    case XmlRpc::XmlRpcValue::TypeString:
      return static_cast<std::string>(value);
    case XmlRpc::XmlRpcValue::TypeInt:
      return std::to_string(static_cast<int>(value));
    case XmlRpc::XmlRpcValue::TypeDouble: {
      std::ostringstream out;
      out << static_cast<double>(value);
      return out.str();
    }
    default:
      wrongType(name, "a string");
  }
}

}  // namespace

int ParameterReader::requiredInt(const std::string& name) const {
  XmlRpc::XmlRpcValue value = fetch(node_, name);
  return asInt(value, name);
}

double ParameterReader::requiredDouble(const std::string& name) const {
  XmlRpc::XmlRpcValue value = fetch(node_, name);
  return asDouble(value, name);
}

std::string ParameterReader::requiredString(const std::string& name) const {
  XmlRpc::XmlRpcValue value = fetch(node_, name);
  return asString(value, name);
}

int ParameterReader::optionalInt(const std::string& name, int fallback) const {
  return has(name) ? requiredInt(name) : fallback;
}

double ParameterReader::optionalDouble(const std::string& name, double fallback) const {
  return has(name) ? requiredDouble(name) : fallback;
}

std::string ParameterReader::optionalString(const std::string& name, const std::string& fallback) const {
  return has(name) ? requiredString(name) : fallback;
}

bool ParameterReader::optionalBool(const std::string& name, bool fallback) const {
  if (!has(name)) return fallback;
  XmlRpc::XmlRpcValue value = fetch(node_, name);
  if (value.getType() != XmlRpc::XmlRpcValue::TypeBoolean) wrongType(name, "true or false");
  return static_cast<bool>(value);
}

std::vector<VertexId> parseVertexList(const std::string& name, const std::string& text) {
  std::vector<VertexId> ids;
  if (text.find_first_not_of(" \t") == std::string::npos) return ids;
  std::string error;
  if (!swarm_coverage::parseVertexList(text, &ids, &error)) throw ParameterError("parameter ~" + name + ": " + error);
  return ids;
}

namespace {

/// A core refusal in the words of the node parameters (`map_file` names the map).
ParameterError parameterError(const CoverageProblemError& e, const std::string& map_file) {
  switch (e.reason()) {
    case CoverageProblemError::Reason::kNoFreeCell:
      return ParameterError("the map has no free cell to start on");
    case CoverageProblemError::Reason::kStartCount:
      return ParameterError(std::string("parameter ~starts: ") + e.what());
    case CoverageProblemError::Reason::kBadStart:
      return ParameterError(std::string("bad start vertex: ") + e.what());
    case CoverageProblemError::Reason::kUnreachable:
      break;
  }
  return ParameterError(std::to_string(e.unreachableCells()) + " free cells of " + map_file +
                        " are unreachable from the starts (set ~allow_unreachable to cover the rest)");
}

void requireRobots(int robots) {
  if (robots < 1) throw ParameterError("parameter ~robots must be at least 1, not " + std::to_string(robots));
}

}  // namespace

std::vector<VertexId> resolveStarts(const NavigationGraph& graph, const std::string& starts_text, int robots) {
  requireRobots(robots);
  const std::vector<VertexId> listed = parseVertexList("starts", starts_text);
  try {
    return settleStarts(graph, listed, robots);
  } catch (const CoverageProblemError& e) {
    throw parameterError(e, "");
  }
}

GridMap loadMapParameter(const std::string& path) {
  try {
    return loadMap(path);
  } catch (const MapFormatError& e) {
    throw ParameterError(std::string("parameter ~map: ") + e.what());
  }
}

CoverageProblem loadCoverageProblemParameters(const std::string& map_file, const std::string& starts_text, int robots,
                                              bool allow_unreachable) {
  requireRobots(robots);
  NavigationGraph graph(loadMapParameter(map_file));
  const std::vector<VertexId> listed = parseVertexList("starts", starts_text);
  try {
    return makeCoverageProblem(std::move(graph), listed, robots, allow_unreachable);
  } catch (const CoverageProblemError& e) {
    throw parameterError(e, map_file);
  }
}

ControlMode parseControlMode(const std::string& text) {
  if (text == "sim") return ControlMode::kSim;
  if (text == "field") return ControlMode::kField;
  throw ParameterError("control mode '" + text + "' is neither 'sim' nor 'field'");
}

void requirePositive(double value, const std::string& name, const std::string& unit) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw ParameterError("parameter ~" + name + " must be positive" + (unit.empty() ? "" : " " + unit));
}

void requireNonNegative(double value, const std::string& name, const std::string& unit) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw ParameterError("parameter ~" + name + " must be >= 0" + (unit.empty() ? "" : " " + unit));
}

int parsePositionalInt(const std::string& what, const std::string& text) {
  std::size_t used = 0;
  try {
    const int value = std::stoi(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw ParameterError("positional argument " + what + ": '" + text + "' is not an integer");
}

double parsePositionalDouble(const std::string& what, const std::string& text) {
  std::size_t used = 0;
  try {
    const double value = std::stod(text, &used);
    if (used == text.size()) return value;
  } catch (const std::exception&) {
  }
  throw ParameterError("positional argument " + what + ": '" + text + "' is not a number");
}

std::vector<std::string> positionalArguments(int argc, char** argv) {
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.find(":=") == std::string::npos) args.push_back(arg);
  }
  return args;
}

}  // namespace swarm_coverage
