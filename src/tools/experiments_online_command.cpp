// `coverage experiments-online`: thesis chapter 5 for the online algorithms (Sets 1-4, Table 5.1, §5.2) with
// many seeded samples per configuration; writes CSV/JSON for scripts/plot_online.py.
#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_args.h"
#include "commands.h"
#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/json_writer.h"
#include "swarm_coverage/core/map_io.h"
#include "swarm_coverage/online/experiment.h"
#include "swarm_coverage/online/online_algorithm_factory.h"

namespace swarm_coverage {
namespace tools {

namespace {

const char* const kUsage =
    "usage: coverage experiments-online --out-dir DIR [--samples N] [--seed S] [--algorithms A,B,..]\n"
    "                                   [--sets S,T,..] [--max-steps S] [--lambda L1,L2,L3]\n"
    "                                   [--heatmap-steps T1,T2,..] [--async-jitter J] [--quiet]\n"
    "                                   [--maps MAP1,MAP2,.. [--map-robots R1,..] [--map-min-visits C1,..]\n"
    "                                   [--offline-cache DIR]]\n"
    "\n"
    "Runs the experiments of thesis chapter 5 for the online algorithms on N seeded samples per configuration\n"
    "and writes into DIR (which must exist):\n"
    "  online_experiments.csv   one row per configuration: mean and 95% CI half-width (Student t) of the\n"
    "                           longest, total and std of path lengths [moves], completion rate, ...\n"
    "  online_experiments.json  the same rows as JSON, with the options used\n"
    "  robot_sweep_loss.csv     sets 'sweep': the loss of eq. 5.2 per robot count and R_best (eq. 5.3)\n"
    "  count_maps.csv           mean visits per cell of a 5x5 free grid, 3 robots from cell (row 2, col 0), after\n"
    "                           T synchronous steps (also with --async-jitter), for pg with uniform and\n"
    "                           optimised P, nc, lrta, ec\n"
    "\n"
    "  --samples N          samples per configuration (default 50, >= 2)\n"
    "  --seed S             base seed (default 1). Sample k of a configuration uses the map\n"
    "                       generateRandomMap(omega, size, size, mix(S, size, omega, k)) and the simulation seed\n"
    "                       mix(S, k): all algorithms see the same k-th map; every robot starts at the map's\n"
    "                       first free cell\n"
    "  --algorithms A,..    subset of nc,lrta,ec,pg (default all four)\n"
    "  --sets S,..          subset of 1,2,3,4,single,single_lrta_values,sweep,maps (default all; maps only\n"
    "                       with --maps)\n"
    "  --max-steps S        step budget of one run (default 1000000); incomplete samples are left out of the\n"
    "                       statistics and lower the completion rate\n"
    "  --lambda L1,L2,L3    weights of eq. 5.2 for max, total, std (default 1,0.5,0.05)\n"
    "  --async-jitter J     asynchronous simulation, a move lasts 1 +- J time units (0 < J < 1; default:\n"
    "                       synchronous steps); --max-steps is then a time budget\n"
    "  --heatmap-steps T,.. steps of the count maps (default 100,200; 'none' skips them)\n"
    "  --maps MAP1,..       set 'maps' (issue 16): the algorithms on these map files (any format of\n"
    "                       `coverage check-map`), each cut to the part reachable from its first free cell,\n"
    "                       where every robot starts; sample k differs from the others only in the\n"
    "                       simulation seed mix(S, k). The CSV's column 'map' names the map\n"
    "  --map-robots R1,..   robot counts of set 'maps' (default 10,50)\n"
    "  --map-min-visits C,. min c values of set 'maps' (default 1,2,10)\n"
    "  --offline-cache DIR  set 'maps': read PG*'s offline phase from DIR, or write it there (the cache of\n"
    "                       `coverage online --offline-cache DIR`; default: none, computed in every run)\n"
    "  --quiet              no progress on stderr\n"
    "  -h, --help           this text\n"
    "\n"
    "pg runs PatrolGRAPH*'s offline phase (epsilon 0.1) once per distinct map. Progress ('configuration k of K')\n"
    "goes to stderr. Exit codes: 0 ok, 2 bad arguments or unwritable DIR (nothing written), 1 internal error.\n";

const std::vector<std::string> kSets = {"1", "2", "3", "4", "single", "single_lrta_values", "sweep", "maps"};

constexpr double kNoMax = std::numeric_limits<double>::infinity();

struct Options {
  std::string out_dir;
  ExperimentOptions experiment;
  std::vector<std::string> algorithms = onlineAlgorithmNames();
  std::vector<std::string> sets = kSets;
  LossWeights weights;
  std::vector<long long> heatmap_steps = {100, 200};
  std::vector<std::string> maps;  ///< set "maps": the map files
  std::vector<int> map_robots = {10, 50};
  std::vector<int> map_min_visits = {1, 2, 10};
  bool quiet = false;
};

/// The integers of a comma-separated option value, each in [min, max]. @throw UsageError naming `option`.
std::vector<int> parseIntegerList(const std::string& option, const std::string& text, int min, int max) {
  std::vector<int> out;
  for (const std::string& item : splitList(text)) out.push_back(static_cast<int>(parseInteger(option, item, min, max)));
  if (out.empty()) throw UsageError(option + " lists no value");
  return out;
}

bool contains(const std::vector<std::string>& list, const std::string& item) {
  for (const std::string& s : list)
    if (s == item) return true;
  return false;
}

Options parse(const ParsedArguments& parsed) {
  Options o;
  requireOperands(parsed, 0, 0, "");
  if (!parsed.has("--out-dir")) throw UsageError("--out-dir is required");
  o.out_dir = parsed.value("--out-dir");
  if (parsed.has("--samples"))
    o.experiment.samples = static_cast<int>(parseInteger("--samples", parsed.value("--samples"), 2, 1000000));
  if (parsed.has("--seed"))
    o.experiment.seed =
        static_cast<std::uint64_t>(parseInteger("--seed", parsed.value("--seed"), 0, 9223372036854775807LL));
  if (parsed.has("--max-steps"))
    o.experiment.max_steps = parseInteger("--max-steps", parsed.value("--max-steps"), 1, 1000000000000LL);
  if (parsed.has("--algorithms")) {
    o.algorithms = splitList(parsed.value("--algorithms"));
    if (o.algorithms.empty()) throw UsageError("--algorithms lists no algorithm");
    for (const std::string& a : o.algorithms)
      if (!contains(onlineAlgorithmNames(), a))
        throw UsageError("--algorithms: '" + a + "' is not one of nc, lrta, ec, pg");
  }
  if (parsed.has("--sets")) {
    o.sets = splitList(parsed.value("--sets"));
    if (o.sets.empty()) throw UsageError("--sets lists no set");
    for (const std::string& s : o.sets)
      if (!contains(kSets, s))
        throw UsageError("--sets: '" + s + "' is not one of 1, 2, 3, 4, single, single_lrta_values, sweep, maps");
  }
  if (parsed.has("--maps")) {
    o.maps = splitList(parsed.value("--maps"));
    if (o.maps.empty()) throw UsageError("--maps lists no map file");
  }
  if (parsed.has("--map-robots"))
    o.map_robots = parseIntegerList("--map-robots", parsed.value("--map-robots"), 1, kMaxRobots);
  if (parsed.has("--map-min-visits"))
    o.map_min_visits = parseIntegerList("--map-min-visits", parsed.value("--map-min-visits"), 1, 1000000);
  if (o.maps.empty() && parsed.has("--sets") && contains(o.sets, "maps"))
    throw UsageError("--sets maps needs --maps MAP1,..");
  if (o.maps.empty() && (parsed.has("--map-robots") || parsed.has("--map-min-visits") || parsed.has("--offline-cache")))
    throw UsageError("--map-robots, --map-min-visits and --offline-cache apply to --maps only");
  if (parsed.has("--offline-cache")) {
    o.experiment.offline_cache_dir = parsed.value("--offline-cache");
    if (o.experiment.offline_cache_dir.empty()) throw UsageError("--offline-cache needs a folder");
  }
  if (!o.maps.empty() && !contains(o.sets, "maps")) throw UsageError("--maps needs the set 'maps' in --sets");
  if (parsed.has("--lambda")) {
    const std::vector<std::string> l = splitList(parsed.value("--lambda"));
    if (l.size() != 3) throw UsageError("--lambda needs three comma-separated weights");
    o.weights.max_length = parseNumber("--lambda", l[0], 0.0, kNoMax);
    o.weights.total_length = parseNumber("--lambda", l[1], 0.0, kNoMax);
    o.weights.std_length = parseNumber("--lambda", l[2], 0.0, kNoMax);
  }
  if (parsed.has("--heatmap-steps")) {
    o.heatmap_steps.clear();
    if (parsed.value("--heatmap-steps") != "none") {
      for (const std::string& t : splitList(parsed.value("--heatmap-steps")))
        o.heatmap_steps.push_back(parseInteger("--heatmap-steps", t, 1, 100000000));
      if (o.heatmap_steps.empty()) throw UsageError("--heatmap-steps lists no step count");
    }
  }
  if (parsed.has("--async-jitter")) {
    o.experiment.move_time_jitter = parseNumber("--async-jitter", parsed.value("--async-jitter"), 0.0, 1.0, true);
    if (o.experiment.move_time_jitter == 0.0) throw UsageError("--async-jitter must be in (0, 1)");
  }
  o.quiet = parsed.has("--quiet");
  return o;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << v;
  return s.str();
}

/// robot_sweep_loss.csv: per (algorithm, size) of set "sweep", the loss of every robot count and R_best.
std::string sweepLossCsv(const std::vector<ExperimentRow>& rows, const LossWeights& weights) {
  std::map<std::pair<std::string, int>, std::vector<const ExperimentRow*>> groups;
  std::vector<std::pair<std::string, int>> order;
  for (const ExperimentRow& r : rows) {
    if (r.config.set != "sweep") continue;
    const auto key = std::make_pair(r.config.algorithm, r.config.size);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  std::ostringstream out;
  out << "algorithm,size,robots,max_mean,total_mean,std_mean,lambda1,lambda2,lambda3,loss,r_best\n";
  for (const auto& key : order) {
    std::vector<RobotCountIndexes> indexes;
    for (const ExperimentRow* r : groups[key])
      indexes.push_back({r->config.robots, r->max_length.mean, r->total_length.mean, r->std_length.mean});
    const std::vector<double> loss = robotCountLoss(indexes, weights);
    const int best = bestRobotCount(indexes, weights);
    for (std::size_t i = 0; i < indexes.size(); ++i)
      out << key.first << "," << key.second << "," << indexes[i].robots << "," << fixed(indexes[i].max_length, 8) << ","
          << fixed(indexes[i].total_length, 8) << "," << fixed(indexes[i].std_length, 8) << "," << weights.max_length
          << "," << weights.total_length << "," << weights.std_length << "," << fixed(loss[i], 8) << "," << best
          << "\n";
  }
  return out.str();
}

/// count_maps.csv for Figs. 3.2-3.5 analogues.
std::string countMapsCsv(OnlineExperimentRunner* runner, const Options& o, std::string* json) {
  const int size = 5, robots = 3;
  const GridMap map(size, size);
  const VertexId start = map.idOf(2, 0);
  const TransitionOptimizationResult& optimised = runner->optimisedMatrix(map);
  struct Variant {
    const char* name;
    const char* algorithm;
    const TransitionMatrix* p;
  };
  const std::vector<Variant> variants = {{"pg_uniform", "pg", nullptr},
                                         {"pg_optimised", "pg", &optimised.p},
                                         {"nc", "nc", nullptr},
                                         {"lrta", "lrta", nullptr},
                                         {"ec", "ec", nullptr}};
  std::ostringstream out;
  out << "variant,steps,width,height,cell,row,col,mean_visits\n";
  for (long long steps : o.heatmap_steps)
    for (const Variant& v : variants) {
      const std::vector<double> mean =
          meanCountMap(map, v.algorithm, robots, start, steps, o.experiment.samples, o.experiment.seed, v.p);
      for (VertexId id = 0; id < map.cellCount(); ++id)
        out << v.name << "," << steps << "," << size << "," << size << "," << id << "," << map.rowOf(id) << ","
            << map.colOf(id) << "," << fixed(mean[id], 8) << "\n";
    }
  JsonWriter w;
  w.beginObject();
  w.key("size");
  w.value(size);
  w.key("robots");
  w.value(robots);
  w.key("start");
  w.value(start);
  w.key("samples");
  w.value(o.experiment.samples);
  w.key("optimised_residual");
  w.value(optimised.residual);
  w.key("uniform_residual");
  w.value(optimised.uniform_residual);
  w.endObject();
  *json = w.str();
  return out.str();
}

/// The map files of set "maps" as a JSON array of strings.
std::string mapsJson(const std::vector<std::string>& maps) {
  JsonWriter w;
  w.beginArray();
  for (const std::string& m : maps) w.value(m);
  w.endArray();
  return w.str();
}

}  // namespace

std::string experimentsOnlineUsage() { return kUsage; }

int experimentsOnlineCommand(const Arguments& args) {
  Options o;
  int exit_code = kExitOk;
  const std::vector<OptionSpec> specs = {{"--out-dir", true, false},      {"--samples", true, false},
                                         {"--seed", true, false},         {"--algorithms", true, false},
                                         {"--sets", true, false},         {"--max-steps", true, false},
                                         {"--lambda", true, false},       {"--heatmap-steps", true, false},
                                         {"--async-jitter", true, false}, {"--quiet", false, false},
                                         {"--maps", true, false},         {"--map-robots", true, false},
                                         {"--map-min-visits", true, false}, {"--offline-cache", true, false}};
  if (!readCommandLine(
          args, specs, "experiments-online", kUsage, [&o](const ParsedArguments& parsed) { o = parse(parsed); },
          &exit_code)) {
    return exit_code;
  }
  // Fail early (exit 2) when DIR is not writable, before minutes of work.
  const std::string probe = o.out_dir + "/.experiments_online_probe";
  try {
    writeFileAtomically(probe, "");
  } catch (const FileWriteError& e) {
    return reportBadInput(std::cerr, e.what());
  }
  std::remove(probe.c_str());
  // Read every map file of set "maps" now (exit 2 naming the file), not after minutes of other sets.
  for (const std::string& file : o.maps) {
    try {
      fixedMapOf(file);
    } catch (const MapFormatError& e) {
      return reportBadInput(std::cerr, e.what());
    } catch (const std::invalid_argument& e) {
      return reportBadInput(std::cerr, e.what());
    }
  }

  std::vector<ExperimentConfiguration> configs;
  for (const ExperimentConfiguration& c : chapter5Configurations(o.algorithms))
    if (contains(o.sets, c.set)) configs.push_back(c);
  if (!o.maps.empty()) {
    const std::vector<ExperimentConfiguration> fixed =
        fixedMapConfigurations(o.algorithms, o.maps, o.map_robots, o.map_min_visits);
    configs.insert(configs.end(), fixed.begin(), fixed.end());
  }

  const auto t0 = std::chrono::steady_clock::now();
  OnlineExperimentRunner runner(o.experiment);
  std::vector<ExperimentRow> rows;
  std::ostringstream csv, json;
  csv << experimentCsvHeader() << "\n";
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const ExperimentConfiguration& c = configs[i];
    if (!o.quiet) {
      std::cerr << "configuration " << i + 1 << " of " << configs.size() << ": " << c.algorithm << " set " << c.set;
      if (c.map_file.empty())
        std::cerr << " " << c.size << "x" << c.size << " omega " << c.omega;
      else
        std::cerr << " " << c.map_file;
      std::cerr << " robots " << c.robots << " min c " << c.min_visits << "\n";
    }
    rows.push_back(runner.run(c));
    csv << experimentCsvLine(rows.back()) << "\n";
  }
  std::string count_csv, count_json = "null";
  if (!o.heatmap_steps.empty()) {
    if (!o.quiet) std::cerr << "count maps (5x5, 3 robots)\n";
    count_csv = countMapsCsv(&runner, o, &count_json);
  }
  const double runtime = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  json << "{\"samples\":" << o.experiment.samples << ",\"seed\":" << o.experiment.seed
       << ",\"max_steps\":" << o.experiment.max_steps << ",\"pg_epsilon\":" << o.experiment.offline.epsilon
       << ",\"start\":\"first free cell of each map, all robots\",\"mode\":\""
       << (o.experiment.move_time_jitter > 0.0 ? "asynchronous" : "synchronous")
       << "\",\"move_time_jitter\":" << o.experiment.move_time_jitter << ",\"lambda\":[" << o.weights.max_length << ","
       << o.weights.total_length << "," << o.weights.std_length << "],\"runtime_s\":" << fixed(runtime, 4)
       << ",\"maps\":" << mapsJson(o.maps)
       << ",\"count_maps\":" << count_json << ",\"rows\":[";
  for (std::size_t i = 0; i < rows.size(); ++i) json << (i ? "," : "") << experimentJson(rows[i]);
  json << "]}\n";

  std::vector<std::pair<std::string, std::string>> files = {
      {o.out_dir + "/online_experiments.csv", csv.str()},
      {o.out_dir + "/online_experiments.json", json.str()},
  };
  if (contains(o.sets, "sweep")) files.emplace_back(o.out_dir + "/robot_sweep_loss.csv", sweepLossCsv(rows, o.weights));
  if (!count_csv.empty()) files.emplace_back(o.out_dir + "/count_maps.csv", count_csv);
  try {
    writeFilesAtomically(files);
  } catch (const FileWriteError& e) {
    return reportBadInput(std::cerr, e.what());
  }
  if (!o.quiet)
    std::cerr << "done: " << rows.size() << " configurations x " << o.experiment.samples << " samples in "
              << fixed(runtime, 3) << " s, written to " << o.out_dir << "\n";
  return kExitOk;
}

}  // namespace tools
}  // namespace swarm_coverage
