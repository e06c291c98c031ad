// The result JSON written by the package's JsonWriter (coverage_report.h toJson) against the same document
// built with nlohmann::ordered_json (nlohmann-json3-dev), for issue 10's decision on the writer (docs/architecture.md).
// Usage: json_benchmark [--size N] [--robots R] [--repeat K]
// The report: an N x N free grid (default 256), R robots (default 10) whose paths together snake over every
// cell, as `coverage plan` would write it. Prints each writer's median time over K runs (default 21), the
// output sizes, and whether the two texts are byte-identical.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "swarm_coverage/core/coverage_report.h"

using namespace swarm_coverage;

namespace {

CoverageReport snakeReport(int size, int robots) {
  const NavigationGraph graph{GridMap(size, size)};
  std::vector<VertexId> snake;
  for (int row = 0; row < size; ++row)
    for (int k = 0; k < size; ++k) snake.push_back(row * size + (row % 2 == 0 ? k : size - 1 - k));
  std::vector<RobotResult> results;
  const std::size_t share = (snake.size() + robots - 1) / robots;
  for (int i = 0; i < robots; ++i) {
    const std::size_t begin = std::min(snake.size(), i * share), end = std::min(snake.size(), begin + share);
    Path path(snake.begin() + static_cast<long>(begin), snake.begin() + static_cast<long>(end));
    if (path.empty()) path.push_back(snake.front());
    results.push_back(RobotResult{i, path.front(), path});
  }
  CoverageReport report = makeCoverageReport(graph, "maps/snake.txt", "greedy-fw", results, 1);
  report.lower_bound = report.metrics.max_length / 2;
  report.lower_bound_kind = "closed-walk";
  report.runtime_s = 0.123456789;
  addExtraField(&report, "gap", static_cast<double>(report.metrics.max_length) / report.lower_bound);
  addExtraField(&report, "time_limit_s", 5.0);
  return report;
}

std::string withNlohmann(const CoverageReport& r) {
  nlohmann::ordered_json j;
  j["map"] = {{"file", r.map_file}, {"width", r.width}, {"height", r.height}, {"free_cells", r.free_cells}};
  j["algorithm"] = r.algorithm;
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const RobotResult& robot : r.robots)
    robots.push_back({{"id", robot.id}, {"start", robot.start}, {"path", robot.path}});
  j["robots"] = std::move(robots);
  j["metrics"] = {{"max_length", r.metrics.max_length},
                  {"total_length", r.metrics.total_length},
                  {"std_length", r.metrics.std_length},
                  {"lower_bound", r.lower_bound},
                  {"lower_bound_kind", r.lower_bound_kind}};
  j["coverage"] = {{"min_visits", r.min_visits}, {"complete", r.complete}};
  j["runtime_s"] = r.runtime_s;
  for (const auto& field : r.extra) j[field.first] = nlohmann::ordered_json::parse(field.second);
  return j.dump() + "\n";
}

template <class Write>
double medianSeconds(int repeat, Write write, std::string* text) {
  std::vector<double> times;
  for (int k = 0; k < repeat; ++k) {
    const auto begin = std::chrono::steady_clock::now();
    *text = write();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  int size = 256, robots = 10, repeat = 21;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      std::cerr << "error: " << a << " needs a value\n";
      return 2;
    }
    const int value = std::atoi(argv[++i]);
    if (a == "--size")
      size = value;
    else if (a == "--robots")
      robots = value;
    else if (a == "--repeat")
      repeat = value;
    else {
      std::cerr << "error: unknown option " << a << "\n";
      return 2;
    }
    if (value < 1) {
      std::cerr << "error: " << a << " must be at least 1\n";
      return 2;
    }
  }
  const CoverageReport report = snakeReport(size, robots);
  std::string ours, theirs;
  const double t_ours = medianSeconds(
      repeat, [&] { return toJson(report); }, &ours);
  const double t_theirs = medianSeconds(
      repeat, [&] { return withNlohmann(report); }, &theirs);
  std::cout << "report: " << size << "x" << size << " grid, " << robots << " robots, " << ours.size() << " bytes\n"
            << "JsonWriter (toJson):    median " << t_ours * 1e3 << " ms over " << repeat << " runs\n"
            << "nlohmann::ordered_json: median " << t_theirs * 1e3 << " ms over " << repeat << " runs, "
            << theirs.size() << " bytes\n"
            << "ratio nlohmann / JsonWriter: " << t_theirs / t_ours << "\n"
            << "byte-identical: " << (ours == theirs ? "yes" : "no") << "\n";
  return 0;
}
