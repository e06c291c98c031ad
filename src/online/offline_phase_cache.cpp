#include "swarm_coverage/online/offline_phase_cache.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "swarm_coverage/core/atomic_file.h"

namespace swarm_coverage {

namespace {

constexpr int kCacheFormat = 1;  // bump when the method's result or the file layout changes

class Fnv1a {
 public:
  void add(const void* data, std::size_t size) {
    const unsigned char* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= bytes[i];
      hash_ *= 1099511628211ULL;
    }
  }
  template <typename T>
  void add(const T& value) {
    add(&value, sizeof value);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::string(value) : std::string();
}

/// mkdir -p; false with `error` set when a component cannot be created.
bool makeDirectories(const std::string& dir, std::string* error) {
  for (std::size_t pos = 1; pos <= dir.size(); ++pos) {
    if (pos != dir.size() && dir[pos] != '/') continue;
    const std::string prefix = dir.substr(0, pos);
    if (::mkdir(prefix.c_str(), 0755) != 0 && errno != EEXIST) {
      *error = "cannot create " + prefix + ": " + std::strerror(errno);
      return false;
    }
  }
  return true;
}

std::string formatResult(const TransitionOptimizationResult& r, const std::string& key) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer,
                "swarm_coverage-offline-phase %d\nkey %s\nmethod %s\nresidual %.17g\nuniform_residual %.17g\n"
                "lower_bound %.17g\niterations %d\nconverged %d\ncertified %d\nseconds %.17g\n",
                kCacheFormat, key.c_str(), r.method.c_str(), r.residual, r.uniform_residual, r.lower_bound,
                r.iterations, r.converged ? 1 : 0, r.certified ? 1 : 0, r.seconds);
  return buffer;
}

/// Reads KEY.result into `r` (all but p); false if it is missing, of another key or malformed.
bool readResult(const std::string& path, const std::string& key, TransitionOptimizationResult* r) {
  std::ifstream in(path);
  if (!in) return false;
  std::map<std::string, std::string> fields;
  std::string name, value;
  while (in >> name >> value) fields[name] = value;
  const char* required[] = {"swarm_coverage-offline-phase", "key", "method", "residual", "uniform_residual",
                            "lower_bound", "iterations", "converged", "certified", "seconds"};
  for (const char* f : required)
    if (fields.count(f) == 0) return false;
  if (fields["swarm_coverage-offline-phase"] != std::to_string(kCacheFormat) || fields["key"] != key) return false;
  try {
    r->method = fields["method"];
    r->residual = std::stod(fields["residual"]);
    r->uniform_residual = std::stod(fields["uniform_residual"]);
    r->lower_bound = std::stod(fields["lower_bound"]);
    r->iterations = std::stoi(fields["iterations"]);
    r->converged = fields["converged"] == "1";
    r->certified = fields["certified"] == "1";
    r->seconds = std::stod(fields["seconds"]);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

}  // namespace

std::string defaultOfflinePhaseCacheDir() {
  const std::string own = environment("SWARM_COVERAGE_CACHE_DIR");
  if (!own.empty()) return own;
  const std::string xdg = environment("XDG_CACHE_HOME");
  if (!xdg.empty()) return xdg + "/swarm_coverage/offline-phase";
  const std::string home = environment("HOME");
  if (!home.empty()) return home + "/.cache/swarm_coverage/offline-phase";
  return "";
}

std::string offlinePhaseCacheKey(const NavigationGraph& graph, const std::vector<double>& target,
                                 const TransitionOptimizerOptions& options) {
  Fnv1a h;
  h.add(kCacheFormat);
  const GridMap& map = graph.map();
  h.add(map.width());
  h.add(map.height());
  for (VertexId id = 0; id < graph.cellCount(); ++id) h.add(static_cast<char>(graph.isVertex(id) ? 1 : 0));
  h.add(target.size());
  for (double w : target) h.add(w);
  h.add(options.epsilon);
  h.add(static_cast<int>(options.method));
  h.add(options.certificate_tolerance);
  if (options.method == OfflinePhaseMethod::kProjectedGradient) {
    h.add(options.max_iterations);
    h.add(options.tolerance);
  }
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h.value()));
  return buffer;
}

CachedOfflinePhase optimizeTransitionMatrixCached(const NavigationGraph& graph, const std::vector<double>& target,
                                                  const TransitionOptimizerOptions& options,
                                                  const std::string& cache_dir) {
  if (cache_dir.empty()) return CachedOfflinePhase{optimizeTransitionMatrix(graph, target, options), false, "", ""};
  const std::string key = offlinePhaseCacheKey(graph, target, options);
  const std::string matrix_file = cache_dir + "/" + key + ".ptm";
  const std::string result_file = cache_dir + "/" + key + ".result";
  TransitionOptimizationResult cached(TransitionMatrix::uniform(graph));
  std::string warning;
  if (readResult(result_file, key, &cached)) {
    try {
      cached.p = loadTransitionMatrix(graph, matrix_file);
      return CachedOfflinePhase{cached, true, matrix_file, ""};
    } catch (const std::exception& e) {
      warning = std::string("offline-phase cache entry unusable, recomputed: ") + e.what();
    }
  }
  CachedOfflinePhase computed{optimizeTransitionMatrix(graph, target, options), false, matrix_file, warning};
  std::string error;
  if (!makeDirectories(cache_dir, &error)) {
    computed.warning = "offline-phase cache not written: " + error;
    computed.file.clear();
    return computed;
  }
  try {
    writeFilesAtomically({{matrix_file, formatTransitionMatrix(computed.result.p, graph)},
                          {result_file, formatResult(computed.result, key)}});
  } catch (const FileWriteError& e) {
    computed.warning = std::string("offline-phase cache not written: ") + e.what();
    computed.file.clear();
  }
  return computed;
}

}  // namespace swarm_coverage
