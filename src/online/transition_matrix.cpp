#include "swarm_coverage/online/transition_matrix.h"

#include <Eigen/SparseLU>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "swarm_coverage/core/atomic_file.h"
#include "swarm_coverage/core/file_format_error.h"
#include "swarm_coverage/online/stationary_flow_program.h"

namespace swarm_coverage {

namespace {

constexpr double kRowTolerance = 1e-9;
constexpr int kMaxRowLength = 4;  // NavigationGraph is 4-connected

int rowEnd(const EdgeIndex& index, VertexId v) {
  return v + 1 < index.cellCount() ? index.offset(v + 1) : index.directedEdgeCount();
}

void checkRows(const EdgeIndex& index, const std::vector<double>& p) {
  for (VertexId v = 0; v < index.cellCount(); ++v) {
    const int begin = index.offset(v);
    const int end = rowEnd(index, v);
    if (begin == end) continue;
    double sum = 0.0;
    for (int e = begin; e < end; ++e) sum += p[e];
    if (std::fabs(sum - 1.0) > kRowTolerance)
      throw std::invalid_argument("transition matrix: row of vertex " + std::to_string(v) + " sums to " +
                                  std::to_string(sum) + ", not 1");
  }
}

/// Euclidean projection of x[0..n) (n <= kMaxRowLength) onto {y : sum y = 1, y_j >= eps}: the standard
/// sort-based simplex projection of x - eps onto {sum = 1 - n eps, >= 0}.
void projectRow(double* x, int n, double eps) {
  const double z = 1.0 - n * eps;
  std::array<double, kMaxRowLength> u;
  for (int j = 0; j < n; ++j) u[j] = x[j] - eps;
  for (int j = 1; j < n; ++j)  // insertion sort, descending (n <= 4)
    for (int k = j; k > 0 && u[k - 1] < u[k]; --k) std::swap(u[k - 1], u[k]);
  double cumulative = 0.0;
  double theta = 0.0;
  for (int j = 0; j < n; ++j) {
    cumulative += u[j];
    const double t = (cumulative - z) / (j + 1);
    if (u[j] - t > 0.0) theta = t;
  }
  for (int j = 0; j < n; ++j) x[j] = eps + std::max(x[j] - eps - theta, 0.0);
}

/// The stationary distribution and the exact gradient of f(P) = ||lambda(P) - target||^2.
///
/// lambda solves M lambda = e_k, where M is (I - P)^T with its row k (the last vertex) replaced by 1^T
/// (eq. 3.5 with C = 1, one redundant balance equation dropped): sparse, factorised by SparseLU with the
/// pattern analysed once. For a stochastic perturbation dP, M d lambda = (dP^T lambda with entry k set to 0),
/// so with h = M^-T (lambda - target): d f / d p_ij = 2 lambda_i h_j (j != k), 0 (j = k). This differs from
/// the symmetric form 2 lambda_i g_j, g = (I - P + 1 1^T)^-1 (lambda - target), by a constant per row, which
/// the row-simplex projection and the zero row sums of every feasible step ignore.
class StationaryModel {
 public:
  StationaryModel(const NavigationGraph& graph, const EdgeIndex& index, Eigen::VectorXd target)
      : graph_(graph), index_(index), target_(std::move(target)), n_(graph.vertexCount()) {
    std::vector<Eigen::Triplet<double>> triplets;
    for (int i = 0; i < n_; ++i) {
      const VertexId v = graph.vertices()[i];
      if (i != last()) triplets.emplace_back(i, i, 1.0);
      for (int e = index.offset(v); e < rowEnd(index, v); ++e) {
        const int j = graph.denseIndex(index.target(e));
        if (j != last()) triplets.emplace_back(j, i, -1.0);  // placeholder value, set per evaluation
      }
      triplets.emplace_back(last(), i, 1.0);
    }
    m_.resize(n_, n_);
    m_.setFromTriplets(triplets.begin(), triplets.end());  // duplicates (i, i) from an edge cannot occur
    m_.makeCompressed();
    lu_.analyzePattern(m_);
  }

  /// Factorises M(P) and computes lambda(P) and f; false if M is numerically singular.
  bool evaluate(const std::vector<double>& p, double* f) {
    for (int i = 0; i < n_; ++i) {
      const VertexId v = graph_.vertices()[i];
      for (int e = index_.offset(v); e < rowEnd(index_, v); ++e) {
        const int j = graph_.denseIndex(index_.target(e));
        if (j != last()) m_.coeffRef(j, i) = -p[e];
      }
    }
    lu_.factorize(m_);
    if (lu_.info() != Eigen::Success) return false;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n_);
    rhs(last()) = 1.0;
    lambda_ = lu_.solve(rhs);
    *f = (lambda_ - target_).squaredNorm();
    return std::isfinite(*f);
  }

  /// Gradient at the point of the last successful evaluate().
  void gradient(std::vector<double>* grad) {
    const Eigen::VectorXd h = lu_.transpose().solve(Eigen::VectorXd(lambda_ - target_));
    grad->assign(index_.directedEdgeCount(), 0.0);
    for (int i = 0; i < n_; ++i) {
      const VertexId v = graph_.vertices()[i];
      for (int e = index_.offset(v); e < rowEnd(index_, v); ++e) {
        const int j = graph_.denseIndex(index_.target(e));
        (*grad)[e] = j == last() ? 0.0 : 2.0 * lambda_(i) * h(j);
      }
    }
  }

  const Eigen::VectorXd& lambda() const { return lambda_; }

 private:
  int last() const { return n_ - 1; }
  const NavigationGraph& graph_;
  const EdgeIndex& index_;
  Eigen::VectorXd target_;
  int n_;
  Eigen::SparseMatrix<double> m_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu_;
  Eigen::VectorXd lambda_;
};

void requireConnected(const NavigationGraph& graph) {
  if (graph.vertexCount() == 0) throw std::invalid_argument("transition matrix: the graph has no vertex");
  if (graph.components().count() != 1)
    throw std::invalid_argument("transition matrix: the graph is not connected, so P is not irreducible");
}

void projectAll(const NavigationGraph& graph, const EdgeIndex& index, double eps, std::vector<double>* p) {
  for (VertexId v : graph.vertices()) {
    const int begin = index.offset(v);
    projectRow(p->data() + begin, rowEnd(index, v) - begin, eps);
  }
}

}  // namespace

// ---- TransitionMatrix ----

TransitionMatrix TransitionMatrix::uniform(const NavigationGraph& graph) {
  auto index = std::make_shared<const EdgeIndex>(graph);
  std::vector<double> p(index->directedEdgeCount(), 0.0);
  for (VertexId v : graph.vertices()) {
    const int begin = index->offset(v);
    const int end = rowEnd(*index, v);
    for (int e = begin; e < end; ++e) p[e] = 1.0 / (end - begin);
  }
  return TransitionMatrix(std::move(index), std::move(p));
}

TransitionMatrix::TransitionMatrix(std::shared_ptr<const EdgeIndex> index, std::vector<double> probabilities)
    : index_(std::move(index)), p_(std::move(probabilities)) {
  if (!index_) throw std::invalid_argument("TransitionMatrix: null edge index");
  if (static_cast<int>(p_.size()) != index_->directedEdgeCount())
    throw std::invalid_argument("TransitionMatrix: " + std::to_string(p_.size()) + " probabilities for " +
                                std::to_string(index_->directedEdgeCount()) + " directed edges");
  for (double x : p_)
    if (!std::isfinite(x) || x < 0.0) throw std::invalid_argument("TransitionMatrix: negative or non-finite entry");
  checkRows(*index_, p_);
}

double TransitionMatrix::probability(VertexId from, VertexId to) const {
  const int e = index_->edgeId(from, to);
  return e < 0 ? 0.0 : p_[e];
}

double TransitionMatrix::minEdgeProbability() const {
  double m = 1.0;
  for (double x : p_) m = std::min(m, x);
  return m;
}

Eigen::VectorXd stationaryDistribution(const NavigationGraph& graph, const TransitionMatrix& p) {
  requireConnected(graph);
  if (p.edgeIndex() != EdgeIndex(graph))
    throw std::invalid_argument("stationaryDistribution: the transition matrix belongs to another graph");
  StationaryModel model(graph, p.edgeIndex(), Eigen::VectorXd::Zero(graph.vertexCount()));
  double f = 0.0;
  if (!model.evaluate(p.probabilities(), &f))
    throw std::invalid_argument("stationaryDistribution: P is not irreducible");
  return model.lambda();
}

// ---- the offline phase ----

namespace {

/// The linear balance residual of a target: s = P^T lambda* - lambda*, q(P) = ||s||^2 (a convex quadratic;
/// q = 0 exactly when lambda* is stationary for P). d q / d p_ij = 2 lambda*_i s_j. O(|E|) per evaluation.
class BalanceModel {
 public:
  BalanceModel(const NavigationGraph& graph, const EdgeIndex& index, const Eigen::VectorXd& target)
      : graph_(graph), index_(index), target_(target), s_(target.size()) {}
  bool evaluate(const std::vector<double>& p, double* f) {
    s_ = -target_;
    for (int i = 0; i < graph_.vertexCount(); ++i) {
      const VertexId v = graph_.vertices()[i];
      for (int e = index_.offset(v); e < rowEnd(index_, v); ++e)
        s_(graph_.denseIndex(index_.target(e))) += target_(i) * p[e];
    }
    *f = s_.squaredNorm();
    return true;
  }
  void gradient(std::vector<double>* grad) {
    grad->assign(index_.directedEdgeCount(), 0.0);
    for (int i = 0; i < graph_.vertexCount(); ++i) {
      const VertexId v = graph_.vertices()[i];
      for (int e = index_.offset(v); e < rowEnd(index_, v); ++e)
        (*grad)[e] = 2.0 * target_(i) * s_(graph_.denseIndex(index_.target(e)));
    }
  }

 private:
  const NavigationGraph& graph_;
  const EdgeIndex& index_;
  const Eigen::VectorXd& target_;
  Eigen::VectorXd s_;
};

/// Spectral projected gradient (Birgin, Martinez, Raydan 2000, SPG2): Barzilai-Borwein step lengths, a
/// non-monotone Armijo search along the projected direction, every iterate feasible. `model` provides
/// evaluate(x, &f) (false = outside its domain) and gradient(&g) at the last evaluated point. Stops when
/// f < f_stop, when no feasible descent is left, or after max_iterations. Returns the iterations made.
template <typename Model>
int spectralProjectedGradient(Model& model, const NavigationGraph& graph, const EdgeIndex& index, double eps,
                              double f_stop, int max_iterations, std::vector<double>* x, double* f, bool* converged) {
  const double kAlphaMin = 1e-30, kAlphaMax = 1e30, kArmijo = 1e-4;
  const std::size_t kMemory = 10;
  std::vector<double> grad, grad_new, trial(x->size()), d(x->size());
  if (!model.evaluate(*x, f)) throw std::logic_error("offline phase: the starting point is not irreducible");
  model.gradient(&grad);
  std::deque<double> recent{*f};
  double alpha = 1.0;
  {  // first step: alpha = 1 / ||Proj(x - g) - x||_inf
    for (std::size_t e = 0; e < x->size(); ++e) trial[e] = (*x)[e] - grad[e];
    projectAll(graph, index, eps, &trial);
    double m = 0.0;
    for (std::size_t e = 0; e < x->size(); ++e) m = std::max(m, std::fabs(trial[e] - (*x)[e]));
    alpha = m > 0.0 ? std::min(kAlphaMax, std::max(kAlphaMin, 1.0 / m)) : kAlphaMax;
  }
  *converged = *f < f_stop;
  int iteration = 0;
  while (!*converged && iteration < max_iterations) {
    ++iteration;
    for (std::size_t e = 0; e < x->size(); ++e) trial[e] = (*x)[e] - alpha * grad[e];
    projectAll(graph, index, eps, &trial);
    double dmax = 0.0, gd = 0.0;
    for (std::size_t e = 0; e < x->size(); ++e) {
      d[e] = trial[e] - (*x)[e];
      dmax = std::max(dmax, std::fabs(d[e]));
      gd += grad[e] * d[e];
    }
    if (dmax < 1e-15 || gd >= 0.0) {  // no feasible descent direction: a stationary point
      *converged = true;
      break;
    }
    const double f_max = *std::max_element(recent.begin(), recent.end());
    double t = 1.0, f_trial = 0.0;
    bool accepted = false;
    while (t > 1e-12) {
      for (std::size_t e = 0; e < x->size(); ++e) trial[e] = (*x)[e] + t * d[e];
      if (model.evaluate(trial, &f_trial) && f_trial <= f_max + kArmijo * t * gd) {
        accepted = true;
        break;
      }
      t *= 0.5;
    }
    if (!accepted) {  // the step vanished: numerically stationary
      model.evaluate(*x, f);
      *converged = true;
      break;
    }
    model.gradient(&grad_new);
    double ss = 0.0, sy = 0.0;
    for (std::size_t e = 0; e < x->size(); ++e) {
      const double step = trial[e] - (*x)[e];
      ss += step * step;
      sy += step * (grad_new[e] - grad[e]);
    }
    alpha = sy > 0.0 ? std::min(kAlphaMax, std::max(kAlphaMin, ss / sy)) : kAlphaMax;
    x->swap(trial);
    grad.swap(grad_new);
    *f = f_trial;
    recent.push_back(*f);
    if (recent.size() > kMemory) recent.pop_front();
    if (*f < f_stop) *converged = true;
  }
  return iteration;
}

}  // namespace

namespace {

Eigen::VectorXd normalisedTarget(const NavigationGraph& graph, const std::vector<double>& target) {
  const int n = graph.vertexCount();
  Eigen::VectorXd lambda_star = Eigen::VectorXd::Constant(n, 1.0 / n);
  if (target.empty()) return lambda_star;
  if (static_cast<int>(target.size()) != n)
    throw std::invalid_argument("offline phase: target has " + std::to_string(target.size()) + " weights for " +
                                std::to_string(n) + " vertices");
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    if (!(target[i] > 0.0) || !std::isfinite(target[i]))
      throw std::invalid_argument("offline phase: target weights must be positive");
    sum += target[i];
  }
  for (int i = 0; i < n; ++i) lambda_star(i) = target[i] / sum;
  return lambda_star;
}

}  // namespace

double offlineObjective(const NavigationGraph& graph, const TransitionMatrix& p, const std::vector<double>& target,
                        std::vector<double>* gradient) {
  requireConnected(graph);
  if (p.edgeIndex() != EdgeIndex(graph))
    throw std::invalid_argument("offlineObjective: the transition matrix belongs to another graph");
  StationaryModel model(graph, p.edgeIndex(), normalisedTarget(graph, target));
  double f = 0.0;
  if (!model.evaluate(p.probabilities(), &f)) throw std::invalid_argument("offlineObjective: P is not irreducible");
  if (gradient != nullptr) model.gradient(gradient);
  return f;
}

std::string offlinePhaseMethodName(OfflinePhaseMethod method) {
  return method == OfflinePhaseMethod::kFlowProgram ? "flow-program" : "projected-gradient";
}

double TransitionOptimizationResult::relativeGap() const {
  const double f = residual * residual;
  return f > 0.0 ? std::max(0.0, f - lower_bound * lower_bound) / f : 0.0;
}

namespace {

/// The projected-gradient method of optimizeTransitionMatrix; x starts at the uniform P.
int projectedGradient(const NavigationGraph& graph, const EdgeIndex& index, const Eigen::VectorXd& lambda_star,
                      StationaryModel& exact, const TransitionOptimizerOptions& options, std::vector<double>* x,
                      bool* converged) {
  if (graph.vertexCount() > options.max_vertices)
    throw std::invalid_argument("optimizeTransitionMatrix: " + std::to_string(graph.vertexCount()) +
                                " vertices, above the projected gradient's limit of " +
                                std::to_string(options.max_vertices));
  projectAll(graph, index, options.epsilon, x);
  // Phase 1: the convex balance problem min ||P^T lambda* - lambda*||^2 (cheap iterations); where lambda* is
  // attainable it reaches it, elsewhere it is a good start for phase 2.
  BalanceModel balance(graph, index, lambda_star);
  double f = 0.0;
  const double tol2 = options.tolerance * options.tolerance;
  int iterations = spectralProjectedGradient(balance, graph, index, options.epsilon, 1e-4 * tol2,
                                             options.max_iterations, x, &f, converged);
  // Phase 2: eq. 3.7 itself, min ||lambda* - lambda(P)||^2 on its exact gradient.
  iterations +=
      spectralProjectedGradient(exact, graph, index, options.epsilon, tol2, options.max_iterations, x, &f, converged);
  return iterations;
}

}  // namespace

TransitionOptimizationResult optimizeTransitionMatrix(const NavigationGraph& graph, const std::vector<double>& target,
                                                      const TransitionOptimizerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  requireConnected(graph);
  if (graph.maxDegree() > kMaxRowLength) throw std::invalid_argument("optimizeTransitionMatrix: vertex degree above 4");
  if (!(options.epsilon > 0.0) || options.epsilon * graph.maxDegree() > 1.0)
    throw std::invalid_argument("optimizeTransitionMatrix: epsilon must be in (0, 1/max degree]");
  const Eigen::VectorXd lambda_star = normalisedTarget(graph, target);

  const TransitionMatrix start = TransitionMatrix::uniform(graph);
  const std::shared_ptr<const EdgeIndex> index = start.sharedEdgeIndex();
  StationaryModel exact(graph, *index, lambda_star);
  double f = 0.0;
  if (!exact.evaluate(start.probabilities(), &f)) throw std::logic_error("offline phase: singular uniform P");
  const double uniform_residual = std::sqrt(f);

  std::vector<double> x = start.probabilities();
  bool converged = false;
  int iterations = 0;
  double lower_bound_squared = 0.0;
  if (options.method == OfflinePhaseMethod::kFlowProgram) {
    StationaryFlowSolution solution = solveStationaryFlowProgram(graph, *index, lambda_star, options.epsilon);
    x = std::move(solution.p);
    iterations = solution.iterations;
    lower_bound_squared = solution.lower_bound_squared;
  } else {
    iterations = projectedGradient(graph, *index, lambda_star, exact, options, &x, &converged);
  }
  // Rows are exact simplex projections; renormalise away rounding before validating.
  for (VertexId v : graph.vertices()) {
    double sum = 0.0;
    for (int e = index->offset(v); e < rowEnd(*index, v); ++e) sum += x[e];
    for (int e = index->offset(v); e < rowEnd(*index, v); ++e) x[e] /= sum;
  }
  if (!exact.evaluate(x, &f)) throw std::logic_error("offline phase: singular result");
  TransitionOptimizationResult result(TransitionMatrix(index, x));
  result.residual = std::sqrt(f);
  result.uniform_residual = uniform_residual;
  result.lower_bound = std::sqrt(std::min(lower_bound_squared, f));
  result.iterations = iterations;
  result.method = offlinePhaseMethodName(options.method);
  result.certified = options.method == OfflinePhaseMethod::kFlowProgram &&
                     result.residual - result.lower_bound <= options.certificate_tolerance;
  result.converged = converged || result.certified || result.residual < 1e-6;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

// ---- files ----

std::string formatTransitionMatrix(const TransitionMatrix& p, const NavigationGraph& graph) {
  if (p.edgeIndex() != EdgeIndex(graph))
    throw std::invalid_argument("formatTransitionMatrix: the transition matrix belongs to another graph");
  std::string out = "swarm_coverage-transition-matrix 1\n";
  out += "grid " + std::to_string(graph.map().width()) + " " + std::to_string(graph.map().height()) + "\n";
  out += "edges " + std::to_string(p.edgeIndex().directedEdgeCount()) + "\n";
  char buffer[64];
  for (VertexId v : graph.vertices()) {
    for (int e = p.edgeIndex().offset(v); e < rowEnd(p.edgeIndex(), v); ++e) {
      std::snprintf(buffer, sizeof buffer, " %.17g\n", p.probability(e));
      out += std::to_string(v) + " " + std::to_string(p.edgeIndex().target(e)) + buffer;
    }
  }
  return out;
}

void saveTransitionMatrix(const TransitionMatrix& p, const NavigationGraph& graph, const std::string& path) {
  writeFileAtomically(path, formatTransitionMatrix(p, graph));
}

TransitionMatrix loadTransitionMatrix(const NavigationGraph& graph, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw FileFormatError(path, 0, "cannot open the transition matrix file");
  auto fail = [&path](int line, const std::string& why) { return FileFormatError(path, line, why); };
  auto index = std::make_shared<const EdgeIndex>(graph);
  std::string line;
  int line_no = 0;
  auto next_line = [&]() -> bool {
    while (std::getline(in, line)) {
      ++line_no;
      if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  };
  if (!next_line() || line.rfind("swarm_coverage-transition-matrix 1", 0) != 0)
    throw fail(line_no, "not a swarm_coverage transition matrix (version 1)");
  std::string word;
  int w = 0, h = 0, m = 0;
  if (!next_line() || !(std::istringstream(line) >> word >> w >> h) || word != "grid")
    throw fail(line_no, "expected 'grid W H'");
  if (w != graph.map().width() || h != graph.map().height())
    throw fail(line_no, "matrix for a " + std::to_string(w) + "x" + std::to_string(h) + " grid, map is " +
                            std::to_string(graph.map().width()) + "x" + std::to_string(graph.map().height()));
  if (!next_line() || !(std::istringstream(line) >> word >> m) || word != "edges")
    throw fail(line_no, "expected 'edges M'");
  if (m != index->directedEdgeCount())
    throw fail(line_no, std::to_string(m) + " edges, the map has " + std::to_string(index->directedEdgeCount()));
  std::vector<double> p(m, 0.0);
  std::vector<bool> seen(m, false);
  for (int k = 0; k < m; ++k) {
    if (!next_line())
      throw fail(line_no, "file ends after " + std::to_string(k) + " of " + std::to_string(m) + " edges");
    std::istringstream fields(line);
    VertexId from = -1, to = -1;
    double value = 0.0;
    std::string rest;
    if (!(fields >> from >> to >> value) || (fields >> rest)) throw fail(line_no, "expected 'FROM TO P'");
    const int e = index->edgeId(from, to);
    if (e < 0) throw fail(line_no, std::to_string(from) + " -> " + std::to_string(to) + " is not an edge of the map");
    if (seen[e]) throw fail(line_no, "edge " + std::to_string(from) + " -> " + std::to_string(to) + " repeated");
    if (!std::isfinite(value) || value < 0.0 || value > 1.0) throw fail(line_no, "probability outside [0, 1]");
    seen[e] = true;
    p[e] = value;
  }
  if (next_line()) throw fail(line_no, "unexpected content after the last edge");
  try {
    return TransitionMatrix(index, std::move(p));
  } catch (const std::invalid_argument& e) {
    throw fail(0, e.what());
  }
}

}  // namespace swarm_coverage
