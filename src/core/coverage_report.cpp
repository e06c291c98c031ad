#include "swarm_coverage/core/coverage_report.h"

#include <stdexcept>

#include "swarm_coverage/core/json_writer.h"

namespace swarm_coverage {

CoverageReport makeCoverageReport(const NavigationGraph& graph, const std::string& map_file,
                                  const std::string& algorithm, std::vector<RobotResult> robots, int min_visits) {
  CoverageReport r;
  r.map_file = map_file;
  r.width = graph.map().width();
  r.height = graph.map().height();
  r.free_cells = graph.vertexCount();
  r.algorithm = algorithm;
  r.robots = std::move(robots);
  std::vector<Path> paths;
  paths.reserve(r.robots.size());
  for (const RobotResult& robot : r.robots) paths.push_back(robot.path);
  r.metrics = computePathMetrics(paths);
  r.min_visits = min_visits;
  r.complete = isCoverageComplete(graph, countVisits(graph, paths), min_visits);
  return r;
}

void addUnreachableCells(CoverageReport* report, int unreachable) {
  if (unreachable < 0) throw std::invalid_argument("addUnreachableCells: negative count");
  if (report->unreachable_cells >= 0) throw std::invalid_argument("addUnreachableCells: already recorded");
  report->unreachable_cells = unreachable;
  report->free_cells += unreachable;
}

std::string toJson(const CoverageReport& report) {
  JsonWriter w;
  w.beginObject();
  w.key("map");
  w.beginObject();
  w.key("file");
  w.value(report.map_file);
  w.key("width");
  w.value(report.width);
  w.key("height");
  w.value(report.height);
  w.key("free_cells");
  w.value(report.free_cells);
  w.endObject();
  w.key("algorithm");
  w.value(report.algorithm);
  w.key("robots");
  w.beginArray();
  for (const RobotResult& robot : report.robots) {
    w.beginObject();
    w.key("id");
    w.value(robot.id);
    w.key("start");
    w.value(robot.start);
    w.key("path");
    w.beginArray();
    for (VertexId v : robot.path) w.value(v);
    w.endArray();
    w.endObject();
  }
  w.endArray();
  w.key("metrics");
  w.beginObject();
  w.key("max_length");
  w.value(report.metrics.max_length);
  w.key("total_length");
  w.value(report.metrics.total_length);
  w.key("std_length");
  w.value(report.metrics.std_length);
  w.key("lower_bound");
  w.value(report.lower_bound);
  if (!report.lower_bound_kind.empty()) {
    w.key("lower_bound_kind");
    w.value(report.lower_bound_kind);
  }
  w.endObject();
  w.key("coverage");
  w.beginObject();
  w.key("min_visits");
  w.value(report.min_visits);
  w.key("complete");
  w.value(report.complete);
  w.endObject();
  w.key("runtime_s");
  w.value(report.runtime_s);
  if (report.unreachable_cells >= 0) {
    w.key("unreachable_cells");
    w.value(report.unreachable_cells);
  }
  for (const auto& field : report.extra) {
    w.key(field.first);
    w.rawValue(field.second);
  }
  w.endObject();
  return w.str() + "\n";
}

}  // namespace swarm_coverage
