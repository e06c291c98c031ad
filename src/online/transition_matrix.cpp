#include "swarm_coverage/online/transition_matrix.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "swarm_coverage/core/atomic_file.h"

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

/// Dense matrix A = I - P + 1 1^T over the graph's vertices (dense index).
Eigen::MatrixXd systemMatrix(const NavigationGraph& graph, const EdgeIndex& index, const std::vector<double>& p) {
  const int n = graph.vertexCount();
  Eigen::MatrixXd a = Eigen::MatrixXd::Ones(n, n);
  for (int i = 0; i < n; ++i) {
    const VertexId v = graph.vertices()[i];
    a(i, i) += 1.0;
    for (int e = index.offset(v); e < rowEnd(index, v); ++e) a(i, graph.denseIndex(index.target(e))) -= p[e];
  }
  return a;
}

void requireConnected(const NavigationGraph& graph) {
  if (graph.vertexCount() == 0) throw std::invalid_argument("transition matrix: the graph has no vertex");
  if (graph.components().count() != 1)
    throw std::invalid_argument("transition matrix: the graph is not connected, so P is not irreducible");
}

/// f(P) = ||lambda(P) - target||^2 with the LU needed for the gradient.
struct Evaluation {
  double f = 0.0;
  Eigen::VectorXd lambda;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
};

void evaluate(const NavigationGraph& graph, const EdgeIndex& index, const std::vector<double>& p,
              const Eigen::VectorXd& target, Evaluation* out) {
  out->lu.compute(systemMatrix(graph, index, p));
  out->lambda = out->lu.transpose().solve(Eigen::VectorXd::Ones(graph.vertexCount()));
  out->f = (out->lambda - target).squaredNorm();
}

/// d f / d p_e = 2 lambda_i g_j for edge e = (i, j), g = A^-1 (lambda - target).
void gradient(const NavigationGraph& graph, const EdgeIndex& index, const Evaluation& ev, const Eigen::VectorXd& target,
              std::vector<double>* grad) {
  const Eigen::VectorXd g = ev.lu.solve(Eigen::VectorXd(ev.lambda - target));
  grad->assign(index.directedEdgeCount(), 0.0);
  for (int i = 0; i < graph.vertexCount(); ++i) {
    const VertexId v = graph.vertices()[i];
    for (int e = index.offset(v); e < rowEnd(index, v); ++e)
      (*grad)[e] = 2.0 * ev.lambda(i) * g(graph.denseIndex(index.target(e)));
  }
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
  Evaluation ev;
  evaluate(graph, p.edgeIndex(), p.probabilities(), Eigen::VectorXd::Zero(graph.vertexCount()), &ev);
  return ev.lambda;
}

// ---- the offline phase ----

TransitionOptimizationResult optimizeTransitionMatrix(const NavigationGraph& graph, const std::vector<double>& target,
                                                      const TransitionOptimizerOptions& options) {
  requireConnected(graph);
  const int n = graph.vertexCount();
  if (n > options.max_vertices)
    throw std::invalid_argument("optimizeTransitionMatrix: " + std::to_string(n) + " vertices, above the limit of " +
                                std::to_string(options.max_vertices) + " of the dense method");
  if (graph.maxDegree() > kMaxRowLength) throw std::invalid_argument("optimizeTransitionMatrix: vertex degree above 4");
  if (!(options.epsilon > 0.0) || options.epsilon * graph.maxDegree() > 1.0)
    throw std::invalid_argument("optimizeTransitionMatrix: epsilon must be in (0, 1/max degree]");
  Eigen::VectorXd lambda_star = Eigen::VectorXd::Constant(n, 1.0 / n);
  if (!target.empty()) {
    if (static_cast<int>(target.size()) != n)
      throw std::invalid_argument("optimizeTransitionMatrix: target has " + std::to_string(target.size()) +
                                  " weights for " + std::to_string(n) + " vertices");
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      if (!(target[i] > 0.0) || !std::isfinite(target[i]))
        throw std::invalid_argument("optimizeTransitionMatrix: target weights must be positive");
      sum += target[i];
    }
    for (int i = 0; i < n; ++i) lambda_star(i) = target[i] / sum;
  }

  TransitionMatrix start = TransitionMatrix::uniform(graph);
  const std::shared_ptr<const EdgeIndex> index = start.sharedEdgeIndex();
  std::vector<double> x = start.probabilities();
  projectAll(graph, *index, options.epsilon, &x);

  Evaluation ev;
  evaluate(graph, *index, x, lambda_star, &ev);
  TransitionOptimizationResult result{start, 0.0, std::sqrt(ev.f), 0, false};
  std::vector<double> grad, grad_new, trial(x.size()), d(x.size());
  gradient(graph, *index, ev, lambda_star, &grad);

  const double kAlphaMin = 1e-30, kAlphaMax = 1e30, kArmijo = 1e-4;
  const std::size_t kMemory = 10;  // non-monotone line search memory
  std::deque<double> recent{ev.f};
  // First step: alpha = 1 / ||P(x - g) - x||_inf (Birgin-Martinez-Raydan).
  double alpha = 1.0;
  {
    for (std::size_t e = 0; e < x.size(); ++e) trial[e] = x[e] - grad[e];
    projectAll(graph, *index, options.epsilon, &trial);
    double m = 0.0;
    for (std::size_t e = 0; e < x.size(); ++e) m = std::max(m, std::fabs(trial[e] - x[e]));
    alpha = m > 0.0 ? std::min(kAlphaMax, std::max(kAlphaMin, 1.0 / m)) : kAlphaMax;
  }

  int iteration = 0;
  bool converged = std::sqrt(ev.f) < options.tolerance;
  Evaluation ev_new;
  while (!converged && iteration < options.max_iterations) {
    ++iteration;
    for (std::size_t e = 0; e < x.size(); ++e) trial[e] = x[e] - alpha * grad[e];
    projectAll(graph, *index, options.epsilon, &trial);
    double dmax = 0.0, gd = 0.0;
    for (std::size_t e = 0; e < x.size(); ++e) {
      d[e] = trial[e] - x[e];
      dmax = std::max(dmax, std::fabs(d[e]));
      gd += grad[e] * d[e];
    }
    if (dmax < 1e-15 || gd >= 0.0) {  // no feasible descent direction: a stationary point
      converged = true;
      break;
    }
    const double f_max = *std::max_element(recent.begin(), recent.end());
    double t = 1.0;
    bool accepted = false;
    while (t > 1e-12) {
      for (std::size_t e = 0; e < x.size(); ++e) trial[e] = x[e] + t * d[e];
      evaluate(graph, *index, trial, lambda_star, &ev_new);
      if (ev_new.f <= f_max + kArmijo * t * gd) {
        accepted = true;
        break;
      }
      t *= 0.5;
    }
    if (!accepted) {
      converged = true;  // the step vanished: numerically stationary
      break;
    }
    gradient(graph, *index, ev_new, lambda_star, &grad_new);
    double ss = 0.0, sy = 0.0;
    for (std::size_t e = 0; e < x.size(); ++e) {
      const double s = trial[e] - x[e];
      ss += s * s;
      sy += s * (grad_new[e] - grad[e]);
    }
    alpha = sy > 0.0 ? std::min(kAlphaMax, std::max(kAlphaMin, ss / sy)) : kAlphaMax;
    x.swap(trial);
    grad.swap(grad_new);
    std::swap(ev, ev_new);
    recent.push_back(ev.f);
    if (recent.size() > kMemory) recent.pop_front();
    if (std::sqrt(ev.f) < options.tolerance) converged = true;
  }
  // Rows are exact simplex projections; renormalise away rounding before validating.
  for (VertexId v : graph.vertices()) {
    double sum = 0.0;
    for (int e = index->offset(v); e < rowEnd(*index, v); ++e) sum += x[e];
    for (int e = index->offset(v); e < rowEnd(*index, v); ++e) x[e] /= sum;
  }
  result.p = TransitionMatrix(index, x);
  Evaluation final_ev;
  evaluate(graph, *index, x, lambda_star, &final_ev);
  result.residual = std::sqrt(final_ev.f);
  result.iterations = iteration;
  result.converged = converged;
  return result;
}

// ---- files ----

void saveTransitionMatrix(const TransitionMatrix& p, const NavigationGraph& graph, const std::string& path) {
  if (p.edgeIndex() != EdgeIndex(graph))
    throw std::invalid_argument("saveTransitionMatrix: the transition matrix belongs to another graph");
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
  writeFileAtomically(path, out);
}

TransitionMatrix loadTransitionMatrix(const NavigationGraph& graph, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open transition matrix file " + path);
  auto fail = [&path](int line, const std::string& why) {
    return std::invalid_argument(path + ":" + std::to_string(line) + ": " + why);
  };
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
