#include "swarm_coverage/online/stationary_flow_program.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

// OpenBLAS (Debian's BLAS under MUMPS) spins its worker threads with sched_yield while they wait, which on a
// machine shared with other jobs costs more than the threads gain; the offline phase runs it on one thread.
// Weak, so that another BLAS (without this function) links too.
extern "C" void openblas_set_num_threads(int threads) __attribute__((weak));

namespace swarm_coverage {

namespace {

constexpr int kMaxDegree = 4;  // NavigationGraph is 4-connected

int rowEnd(const EdgeIndex& index, VertexId v) {
  return v + 1 < index.cellCount() ? index.offset(v + 1) : index.directedEdgeCount();
}

void requireProgram(const NavigationGraph& graph, const EdgeIndex& index, const Eigen::VectorXd& lambda_star,
                    double epsilon) {
  if (graph.vertexCount() == 0) throw std::invalid_argument("stationary flow program: the graph has no vertex");
  if (graph.components().count() != 1)
    throw std::invalid_argument("stationary flow program: the graph is not connected, so P is not irreducible");
  if (graph.maxDegree() > kMaxDegree) throw std::invalid_argument("stationary flow program: vertex degree above 4");
  if (!(epsilon > 0.0) || epsilon * graph.maxDegree() > 1.0)
    throw std::invalid_argument("stationary flow program: epsilon must be in (0, 1/max degree]");
  if (lambda_star.size() != graph.vertexCount())
    throw std::invalid_argument("stationary flow program: lambda* has the wrong size");
  if (index.cellCount() != graph.cellCount())
    throw std::invalid_argument("stationary flow program: the edge index is of another graph");
}

/// Euclidean projection of x[0..n) onto {y : sum y = 1, y_j >= eps} (sort-based simplex projection).
void projectRow(double* x, int n, double eps) {
  const double z = 1.0 - n * eps;
  std::array<double, kMaxDegree> u;
  for (int j = 0; j < n; ++j) u[j] = x[j] - eps;
  for (int j = 1; j < n; ++j)  // insertion sort, descending (n <= 4)
    for (int k = j; k > 0 && u[k - 1] < u[k]; --k) std::swap(u[k - 1], u[k]);
  double cumulative = 0.0, theta = 0.0;
  for (int j = 0; j < n; ++j) {
    cumulative += u[j];
    const double t = (cumulative - z) / (j + 1);
    if (u[j] - t > 0.0) theta = t;
  }
  for (int j = 0; j < n; ++j) x[j] = eps + std::max(x[j] - eps - theta, 0.0);
}


/// The program of solveStationaryFlowProgram for Ipopt. Columns: Lambda_0..Lambda_{n-1}, then y_e for e in
/// EdgeIndex order. Rows: out_0..out_{n-1}, in_0..in_{n-2}, total. Linear rows, constant Hessian 2 I on Lambda.
class StationaryFlowNlp : public Ipopt::TNLP {
 public:
  StationaryFlowNlp(const NavigationGraph& graph, const EdgeIndex& index, const Eigen::VectorXd& lambda_star,
                    double epsilon)
      : n_(graph.vertexCount()), m_(index.directedEdgeCount()), t_(n_) {
    for (int i = 0; i < n_; ++i) t_[i] = n_ * lambda_star(i);
    const int in_row0 = n_, total_row = 2 * n_ - 1;
    auto add = [this](int row, int column, double value) {
      rows_.push_back(row);
      columns_.push_back(column);
      values_.push_back(value);
    };
    for (int i = 0; i < n_; ++i) {
      const VertexId v = graph.vertices()[i];
      const int degree = rowEnd(index, v) - index.offset(v);
      add(i, i, -(1.0 - degree * epsilon));
      add(total_row, i, 1.0);
      if (i != n_ - 1) add(in_row0 + i, i, -1.0);
      for (int e = index.offset(v); e < rowEnd(index, v); ++e) {
        const int j = graph.denseIndex(index.target(e));
        if (j != n_ - 1) add(in_row0 + j, i, epsilon);
        add(i, n_ + e, 1.0);
        if (j != n_ - 1) add(in_row0 + j, n_ + e, 1.0);
      }
    }
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = n_ + m_;
    m = 2 * n_;
    nnz_jac_g = static_cast<Ipopt::Index>(values_.size());
    nnz_h_lag = n_;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    for (int k = 0; k < n; ++k) {
      x_l[k] = k < n_ ? -1e20 : 0.0;  // Lambda free, y >= 0
      x_u[k] = 1e20;
    }
    for (int r = 0; r < m; ++r) g_l[r] = g_u[r] = r == m - 1 ? n_ : 0.0;
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    for (int k = 0; k < n; ++k) x[k] = k < n_ ? 1.0 : 0.25;
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0.0;
    for (int i = 0; i < n_; ++i) f += (x[i] - t_[i]) * (x[i] - t_[i]);
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    for (int k = 0; k < n; ++k) grad[k] = k < n_ ? 2.0 * (x[k] - t_[k]) : 0.0;
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    std::fill(g, g + m, 0.0);
    for (std::size_t k = 0; k < values_.size(); ++k) g[rows_[k]] += values_[k] * x[columns_[k]];
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* i_row,
                  Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      std::copy(rows_.begin(), rows_.end(), i_row);
      std::copy(columns_.begin(), columns_.end(), j_col);
    } else {
      std::copy(values_.begin(), values_.end(), values);
    }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number obj_factor, Ipopt::Index, const Ipopt::Number*,
              bool, Ipopt::Index, Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override {
    for (int i = 0; i < n_; ++i) {
      if (values == nullptr) {
        i_row[i] = i;
        j_col[i] = i;
      } else {
        values[i] = 2.0 * obj_factor;
      }
    }
    return true;
  }
  /// Stops once the barrier parameter is at its floor and the KKT system needs an inertia correction: from
  /// there Ipopt refactorises with ever larger pivot tolerances for little gain (on Berlin_1_256, iteration 19
  /// alone took as long as the 18 before it). The certificate (stationaryFlowDualBound) judges the point reached.
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number mu, Ipopt::Number, Ipopt::Number regularization_size, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    return !(regularization_size > 0.0 && mu <= 1e-10);
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index m, const Ipopt::Number*, const Ipopt::Number* lambda,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_.assign(x, x + n);
    multipliers_.assign(lambda, lambda + m);
  }

  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  std::vector<double> x_;            ///< Lambda then y
  std::vector<double> multipliers_;  ///< Ipopt's row multipliers (Lagrangian f + mult^T g)

 private:
  int n_, m_;
  std::vector<double> t_;
  std::vector<Ipopt::Index> rows_, columns_;
  std::vector<double> values_;
};

}  // namespace

double stationaryFlowDualBound(const NavigationGraph& graph, const EdgeIndex& index,
                               const Eigen::VectorXd& lambda_star, double epsilon, StationaryFlowMultipliers dual) {
  requireProgram(graph, index, lambda_star, epsilon);
  const int n = graph.vertexCount();
  if (static_cast<int>(dual.out.size()) != n || static_cast<int>(dual.in.size()) != n)
    throw std::invalid_argument("stationaryFlowDualBound: multipliers of the wrong size");
  dual.in[n - 1] = 0.0;  // that row is not in the program
  // Dual feasibility for every y_ij >= 0: out_i + in_j <= 0. Lowering out_i only shrinks the feasible side.
  for (int i = 0; i < n; ++i) {
    const VertexId v = graph.vertices()[i];
    double worst = -std::numeric_limits<double>::infinity();
    for (int e = index.offset(v); e < rowEnd(index, v); ++e)
      worst = std::max(worst, dual.out[i] + dual.in[graph.denseIndex(index.target(e))]);
    if (worst > 0.0) dual.out[i] -= worst;
  }
  // Lambda is free: its part of the Lagrangian is minimised in closed form per vertex.
  double bound = n * dual.total;
  for (int i = 0; i < n; ++i) {
    const VertexId v = graph.vertices()[i];
    const int degree = rowEnd(index, v) - index.offset(v);
    double r = -(1.0 - degree * epsilon) * dual.out[i] - dual.in[i] + dual.total;
    for (int e = index.offset(v); e < rowEnd(index, v); ++e) r += epsilon * dual.in[graph.denseIndex(index.target(e))];
    const double t = n * lambda_star(i);
    bound += -r * t - 0.25 * r * r;
  }
  return bound / (static_cast<double>(n) * n);
}

StationaryFlowSolution solveStationaryFlowProgram(const NavigationGraph& graph, const EdgeIndex& index,
                                                  const Eigen::VectorXd& lambda_star, double epsilon) {
  requireProgram(graph, index, lambda_star, epsilon);
  const int n = graph.vertexCount();
  const int m = index.directedEdgeCount();
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(1);
  Ipopt::SmartPtr<StationaryFlowNlp> nlp = new StationaryFlowNlp(graph, index, lambda_star, epsilon);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("hessian_constant", "yes");
  app->Options()->SetStringValue("jac_c_constant", "yes");
  app->Options()->SetStringValue("jac_d_constant", "yes");
  app->Options()->SetStringValue("mehrotra_algorithm", "yes");  // convex QP: Mehrotra predictor-corrector
  app->Options()->SetNumericValue("tol", 1e-10);
  app->Options()->SetIntegerValue("max_iter", 500);
  // SCOTCH ordering: on Berlin_1_256 MUMPS's automatic choice had used more CPU time after 2 min than SCOTCH
  // for the whole solve.
  app->Options()->SetIntegerValue("mumps_pivot_order", 3);
  // A smaller pivot tolerance than Ipopt's 1e-6: fewer delayed pivots; 30% less CPU time on a 11,000-cell
  // part of Berlin_1_256, same solution.
  app->Options()->SetNumericValue("mumps_pivtol", 1e-8);
  StationaryFlowSolution result;
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("stationary flow program: Ipopt setup");
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  result.solved = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level ||
                  status == Ipopt::User_Requested_Stop;
  result.iterations = IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
  if (nlp->x_.empty()) {  // Ipopt stopped before any solution: uniform P, trivial bound
    nlp->x_.assign(static_cast<std::size_t>(n + m), 1.0);
    nlp->multipliers_.assign(static_cast<std::size_t>(2 * n), 0.0);
  }
  const std::vector<double>& z = nlp->x_;
  // Ipopt's Lagrangian is f + mult^T (g - b); the program's is f - u^T (A z - b): u = -mult.
  result.dual.out.assign(n, 0.0);
  result.dual.in.assign(n, 0.0);
  for (int i = 0; i < n; ++i) result.dual.out[i] = -nlp->multipliers_[i];
  for (int j = 0; j + 1 < n; ++j) result.dual.in[j] = -nlp->multipliers_[n + j];
  result.dual.total = -nlp->multipliers_[2 * n - 1];
  for (double& u : result.dual.out)
    if (!std::isfinite(u)) u = 0.0;
  for (double& u : result.dual.in)
    if (!std::isfinite(u)) u = 0.0;
  if (!std::isfinite(result.dual.total)) result.dual.total = 0.0;
  result.lower_bound_squared = std::max(0.0, stationaryFlowDualBound(graph, index, lambda_star, epsilon, result.dual));

  // P from the flows: x_ij = eps Lambda_i + y_ij, p_ij = x_ij / sum_j x_ij; rows projected for rounding.
  result.p.assign(static_cast<std::size_t>(m), 0.0);
  for (int i = 0; i < n; ++i) {
    const VertexId v = graph.vertices()[i];
    const int begin = index.offset(v), end = rowEnd(index, v);
    const double lambda = std::max(z[i], 0.0);
    double sum = 0.0;
    for (int e = begin; e < end; ++e) sum += result.p[e] = epsilon * lambda + std::max(z[n + e], 0.0);
    for (int e = begin; e < end; ++e)
      result.p[e] = sum > 0.0 && std::isfinite(sum) ? result.p[e] / sum : 1.0 / (end - begin);
    projectRow(result.p.data() + begin, end - begin, epsilon);
  }
  return result;
}

}  // namespace swarm_coverage
