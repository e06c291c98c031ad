#include "swarm_coverage/online/experiment.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "swarm_coverage/core/json_writer.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/core/metrics.h"
#include "swarm_coverage/core/navigation_graph.h"
#include "swarm_coverage/core/random_map.h"
#include "swarm_coverage/core/seeded_random.h"
#include "swarm_coverage/online/coverage_agent.h"
#include "swarm_coverage/online/offline_phase_cache.h"
#include "swarm_coverage/online/online_algorithm_factory.h"
#include "swarm_coverage/online/patrol_graph_star.h"
#include "swarm_coverage/online/swarm_simulator.h"

namespace swarm_coverage {

namespace {

constexpr std::uint64_t kMapStream = 1;
constexpr std::uint64_t kRunStream = 2;

/// Folds `parts` into one well-mixed seed (SplitMix64 after each part).
std::uint64_t mixSeed(std::initializer_list<std::uint64_t> parts) {
  std::uint64_t s = 0x243F6A8885A308D3ULL;
  for (std::uint64_t p : parts) {
    std::uint64_t state = s ^ p;
    s = splitMix64(&state);
  }
  return s;
}

bool knownAlgorithm(const std::string& name) {
  for (const std::string& n : onlineAlgorithmNames())
    if (n == name) return true;
  return false;
}

void validate(const ExperimentConfiguration& c) {
  if (!knownAlgorithm(c.algorithm)) throw std::invalid_argument("experiment: unknown algorithm '" + c.algorithm + "'");
  if (c.robots < 1) throw std::invalid_argument("experiment: robots must be >= 1");
  if (c.min_visits < 1) throw std::invalid_argument("experiment: min_visits must be >= 1");
  if (c.map_file.empty()) {
    if (c.size < 4) throw std::invalid_argument("experiment: size must be >= 4");
    if (c.omega < 0 || c.omega > 3) throw std::invalid_argument("experiment: omega must be in 0..3");
  }
  if (c.lrta_value_stopping && (c.algorithm != "lrta" || c.robots != 1))
    throw std::invalid_argument("experiment: lrta_value_stopping needs lrta and one robot");
}

/// One robot running LRTA* from `start` until min_v c_LRTA(v) >= min_visits (or the budget); its path.
Path runUntilLrtaValues(const OnlineCoverageAlgorithm& lrta, VertexId start, int min_visits, std::uint64_t seed,
                        long long max_steps, bool* complete) {
  CoverageAgent agent(lrta, 0, 1, robotSeed(seed, 0));
  agent.reset({start});
  const std::vector<VertexId>& vertices = lrta.graph().vertices();
  auto done = [&]() {
    for (VertexId v : vertices)
      if (agent.counts().lrta(v) < min_visits) return false;
    return true;
  };
  Path path{start};
  CountUpdate u;
  *complete = done();
  for (long long step = 0; !*complete && step < max_steps; ++step) {
    if (!agent.chooseNext(path.back(), &u)) break;
    path.push_back(u.to);
    *complete = done();
  }
  return path;
}

std::string mapKey(const GridMap& map) {
  std::string key = std::to_string(map.width()) + "x" + std::to_string(map.height()) + ":";
  for (VertexId id = 0; id < map.cellCount(); ++id) key.push_back(map.isBlocked(id) ? '#' : '.');
  return key;
}

std::unique_ptr<OnlineCoverageAlgorithm> makeAlgorithm(const std::string& name, const NavigationGraph& graph,
                                                       const TransitionMatrix* transition) {
  if (name == "pg" && transition != nullptr)
    return std::unique_ptr<OnlineCoverageAlgorithm>(new PatrolGraphStar(graph, *transition));
  return makeOnlineAlgorithm(name, graph);
}

/// "dir/Berlin_1_256.map" -> "Berlin_1_256.map".
std::string baseName(const std::string& file) {
  const std::size_t slash = file.find_last_of('/');
  return slash == std::string::npos ? file : file.substr(slash + 1);
}

void writeSummary(JsonWriter* w, const char* name, const SampleSummary& s) {
  w->key(name);
  w->beginObject();
  w->key("n");
  w->value(s.n);
  w->key("mean");
  w->value(s.mean);
  w->key("stddev");
  w->value(s.stddev);
  w->key("ci95_half");
  w->value(s.ci95_half);
  w->endObject();
}

}  // namespace

std::uint64_t sampleMapSeed(std::uint64_t seed, int size, int omega, int k) {
  return mixSeed({seed, kMapStream, static_cast<std::uint64_t>(size), static_cast<std::uint64_t>(omega),
                  static_cast<std::uint64_t>(k)});
}

std::uint64_t sampleRunSeed(std::uint64_t seed, int k) {
  return mixSeed({seed, kRunStream, static_cast<std::uint64_t>(k)});
}

GridMap sampleMap(const ExperimentConfiguration& config, std::uint64_t seed, int k) {
  if (!config.map_file.empty()) return fixedMapOf(config.map_file);
  return generateRandomMap(config.omega, config.size, config.size, sampleMapSeed(seed, config.size, config.omega, k));
}

GridMap fixedMapOf(const std::string& file) {
  const NavigationGraph graph(loadMap(file));
  if (graph.vertexCount() == 0) throw std::invalid_argument(file + ": the map has no free cell");
  return blockUnreachable(graph, {graph.vertices().front()});
}

std::vector<ExperimentConfiguration> chapter5Configurations(const std::vector<std::string>& algorithms) {
  std::vector<ExperimentConfiguration> out;
  for (const std::string& a : algorithms) {
    if (!knownAlgorithm(a)) throw std::invalid_argument("chapter5Configurations: unknown algorithm '" + a + "'");
    for (int size : {4, 6, 8}) out.push_back({a, "1", size, 1, 3, 1});
    for (int omega : {1, 2, 3}) out.push_back({a, "2", 6, omega, 3, 1});
    for (int robots : {2, 4, 6}) out.push_back({a, "3", 6, 1, robots, 1});
    for (int c : {10, 5, 2, 1}) out.push_back({a, "4", 6, 1, 3, c});
    for (int c : {10, 5, 2, 1}) out.push_back({a, "single", 4, 0, 1, c});
    if (a == "lrta")
      for (int c : {10, 5, 2, 1}) out.push_back({a, "single_lrta_values", 4, 0, 1, c, true});
    for (int size : {5, 10, 15})
      for (int robots = 1; robots <= 10; ++robots) out.push_back({a, "sweep", size, 0, robots, 1});
  }
  return out;
}

std::vector<ExperimentConfiguration> fixedMapConfigurations(const std::vector<std::string>& algorithms,
                                                            const std::vector<std::string>& map_files,
                                                            const std::vector<int>& robots,
                                                            const std::vector<int>& min_visits) {
  std::vector<ExperimentConfiguration> out;
  for (const std::string& a : algorithms) {
    if (!knownAlgorithm(a)) throw std::invalid_argument("fixedMapConfigurations: unknown algorithm '" + a + "'");
    for (const std::string& file : map_files) {
      if (file.empty()) throw std::invalid_argument("fixedMapConfigurations: empty map file name");
      for (int r : robots)
        for (int c : min_visits) {
          ExperimentConfiguration config{a, "maps", 0, -1, r, c};
          config.map_file = file;
          out.push_back(config);
        }
    }
  }
  return out;
}

OnlineExperimentRunner::OnlineExperimentRunner(const ExperimentOptions& options) : options_(options) {
  if (options_.samples < 1) throw std::invalid_argument("OnlineExperimentRunner: samples must be >= 1");
  if (options_.max_steps < 1) throw std::invalid_argument("OnlineExperimentRunner: max_steps must be >= 1");
  if (!(options_.move_time_jitter >= 0.0 && options_.move_time_jitter < 1.0))
    throw std::invalid_argument("OnlineExperimentRunner: move_time_jitter must be in [0, 1)");
}

const TransitionOptimizationResult& OnlineExperimentRunner::optimisedMatrix(const GridMap& map, bool from_disk_cache) {
  const std::string key = mapKey(map);
  auto it = matrices_.find(key);
  if (it == matrices_.end()) {
    const NavigationGraph graph(map);
    const std::string dir = from_disk_cache ? options_.offline_cache_dir : std::string();
    it = matrices_.emplace(key, optimizeTransitionMatrixCached(graph, {}, options_.offline, dir).result).first;
  }
  return it->second;
}

GridMap OnlineExperimentRunner::mapOfSample(const ExperimentConfiguration& config, int k) {
  if (config.map_file.empty()) return sampleMap(config, options_.seed, k);
  auto it = fixed_maps_.find(config.map_file);
  if (it == fixed_maps_.end()) it = fixed_maps_.emplace(config.map_file, fixedMapOf(config.map_file)).first;
  return it->second;
}

ExperimentRow OnlineExperimentRunner::run(const ExperimentConfiguration& config) {
  validate(config);
  ExperimentRow row;
  row.config = config;
  row.samples = options_.samples;
  std::vector<double> max_length, total_length, std_length, steps, free_cells;
  double residual = 0.0, uniform_residual = 0.0, certified = 0.0;
  for (int k = 0; k < options_.samples; ++k) {
    const GridMap map = mapOfSample(config, k);
    const NavigationGraph graph(map);
    const TransitionMatrix* transition = nullptr;
    if (config.algorithm == "pg" && options_.optimise_pg) {
      const TransitionOptimizationResult& r = optimisedMatrix(map, !config.map_file.empty());
      transition = &r.p;
      residual += r.residual;
      uniform_residual += r.uniform_residual;
      certified += r.certified ? 1.0 : 0.0;
    }
    const std::unique_ptr<OnlineCoverageAlgorithm> algorithm = makeAlgorithm(config.algorithm, graph, transition);
    SimulationOptions sim;
    sim.min_visits = config.min_visits;
    sim.max_steps = options_.max_steps;
    sim.seed = sampleRunSeed(options_.seed, k);
    if (options_.move_time_jitter > 0.0) {
      sim.mode = SimulationOptions::Mode::kAsynchronous;
      sim.move_time_jitter = options_.move_time_jitter;
    }
    const std::vector<VertexId> starts(config.robots, graph.vertices().front());
    SimulationResult result;
    if (config.lrta_value_stopping)
      result.paths = {
          runUntilLrtaValues(*algorithm, starts[0], config.min_visits, sim.seed, sim.max_steps, &result.complete)};
    else
      result = simulateSwarm(*algorithm, starts, sim);
    if (config.lrta_value_stopping) result.steps = pathLength(result.paths[0]);
    if (!result.complete) continue;
    ++row.completed;
    const PathMetrics m = computePathMetrics(result.paths);
    max_length.push_back(m.max_length);
    total_length.push_back(static_cast<double>(m.total_length));
    std_length.push_back(m.std_length);
    steps.push_back(static_cast<double>(result.steps));
    free_cells.push_back(graph.vertexCount());
  }
  if (row.completed > 0) {
    row.max_length = summarize(max_length);
    row.total_length = summarize(total_length);
    row.std_length = summarize(std_length);
    row.steps = summarize(steps);
    row.free_cells = summarize(free_cells);
  }
  if (config.algorithm == "pg" && options_.optimise_pg) {
    row.mean_pg_residual = residual / options_.samples;
    row.mean_pg_uniform_residual = uniform_residual / options_.samples;
    row.pg_certified = certified / options_.samples;
  }
  return row;
}

std::vector<double> meanCountMap(const GridMap& map, const std::string& algorithm, int robots, VertexId start,
                                 long long steps, int samples, std::uint64_t seed, const TransitionMatrix* transition) {
  if (!knownAlgorithm(algorithm)) throw std::invalid_argument("meanCountMap: unknown algorithm '" + algorithm + "'");
  if (steps < 0) throw std::invalid_argument("meanCountMap: negative steps");
  if (samples < 1) throw std::invalid_argument("meanCountMap: samples must be >= 1");
  if (robots < 1) throw std::invalid_argument("meanCountMap: robots must be >= 1");
  const NavigationGraph graph(map);
  if (!graph.isVertex(start)) throw std::invalid_argument("meanCountMap: start is not a free cell");
  const std::unique_ptr<OnlineCoverageAlgorithm> alg = makeAlgorithm(algorithm, graph, transition);
  std::vector<double> mean(map.cellCount(), 0.0);
  for (int k = 0; k < samples; ++k) {
    SimulationOptions sim;
    sim.min_visits = std::numeric_limits<int>::max();  // never reached: the run lasts `steps` steps
    sim.max_steps = steps;
    sim.seed = sampleRunSeed(seed, k);
    const SimulationResult result = simulateSwarm(*alg, std::vector<VertexId>(robots, start), sim);
    for (std::size_t id = 0; id < mean.size(); ++id) mean[id] += result.visits[id];
  }
  for (double& v : mean) v /= samples;
  return mean;
}

std::string experimentCsvHeader() {
  return "algorithm,set,size,omega,robots,min_c,samples,completion_rate,max_mean,max_ci95,total_mean,total_ci95,"
         "std_mean,std_ci95,steps_mean,free_cells_mean,pg_residual,pg_uniform_residual,max_sd,total_sd,std_sd,"
         "map,pg_certified";
}

std::string experimentCsvLine(const ExperimentRow& row) {
  std::ostringstream s;
  s << std::setprecision(6);
  const ExperimentConfiguration& c = row.config;
  s << c.algorithm << "," << c.set << "," << c.size << "," << c.omega << "," << c.robots << "," << c.min_visits << ","
    << row.samples << "," << (row.samples > 0 ? static_cast<double>(row.completed) / row.samples : 0.0) << ","
    << row.max_length.mean << "," << row.max_length.ci95_half << "," << row.total_length.mean << ","
    << row.total_length.ci95_half << "," << row.std_length.mean << "," << row.std_length.ci95_half << ","
    << row.steps.mean << "," << row.free_cells.mean << "," << row.mean_pg_residual << ","
    << row.mean_pg_uniform_residual << "," << row.max_length.stddev << "," << row.total_length.stddev << ","
    << row.std_length.stddev << "," << baseName(c.map_file) << "," << row.pg_certified;
  return s.str();
}

std::string experimentJson(const ExperimentRow& row) {
  JsonWriter w;
  w.beginObject();
  w.key("algorithm");
  w.value(row.config.algorithm);
  w.key("set");
  w.value(row.config.set);
  w.key("size");
  w.value(row.config.size);
  w.key("omega");
  w.value(row.config.omega);
  w.key("robots");
  w.value(row.config.robots);
  w.key("min_c");
  w.value(row.config.min_visits);
  if (!row.config.map_file.empty()) {
    w.key("map");
    w.value(row.config.map_file);
  }
  w.key("samples");
  w.value(row.samples);
  w.key("completed");
  w.value(row.completed);
  writeSummary(&w, "max_length", row.max_length);
  writeSummary(&w, "total_length", row.total_length);
  writeSummary(&w, "std_length", row.std_length);
  writeSummary(&w, "steps", row.steps);
  writeSummary(&w, "free_cells", row.free_cells);
  if (row.config.algorithm == "pg") {
    w.key("pg_residual");
    w.value(row.mean_pg_residual);
    w.key("pg_uniform_residual");
    w.value(row.mean_pg_uniform_residual);
    w.key("pg_certified");
    w.value(row.pg_certified);
  }
  w.endObject();
  return w.str();
}

}  // namespace swarm_coverage
