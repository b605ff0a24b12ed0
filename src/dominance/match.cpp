#include "psd/dominance/match.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "psd/core/error.hpp"
#include "sparse_match.hpp"
#include "psd/ot/quadratic.hpp"
#include "psd/ot/sinkhorn.hpp"

namespace psd::dominance {

MatchSolver parse_match_solver(std::string_view text) {
  if (text == "exact") return MatchSolver::kExact;
  if (text == "sinkhorn") return MatchSolver::kSinkhorn;
  if (text == "quadratic") return MatchSolver::kQuadratic;
  throw InvalidArgument(fmt::format("solver must be 'exact', 'sinkhorn' or 'quadratic', got '{}'", text));
}

std::string to_string(MatchSolver solver) {
  switch (solver) {
    case MatchSolver::kExact: return "exact";
    case MatchSolver::kSinkhorn: return "sinkhorn";
    case MatchSolver::kQuadratic: return "quadratic";
  }
  return "?";
}

Plan::Plan(int rows, int cols, SparsePlan entries) : rows_(rows), cols_(cols), sparse_(true), entries_(std::move(entries)) {
  if (entries_.rows.size() != entries_.mass.size() || entries_.cols.size() != entries_.mass.size())
    throw InvalidArgument("Plan: rows, cols and mass differ in length");
  for (std::size_t e = 0; e < entries_.mass.size(); ++e)
    if (entries_.rows[e] < 0 || entries_.rows[e] >= rows || entries_.cols[e] < 0 || entries_.cols[e] >= cols)
      throw InvalidArgument(fmt::format("Plan: entry ({}, {}) outside the {} x {} plan", entries_.rows[e], entries_.cols[e], rows, cols));
}

Plan::Plan(Matrix dense)
    : rows_(static_cast<int>(dense.rows())), cols_(static_cast<int>(dense.cols())), sparse_(false), dense_(std::move(dense)) {}

Matrix Plan::dense() const {
  if (!sparse_) return dense_;
  Matrix out = Matrix::Zero(rows_, cols_);
  for (std::size_t e = 0; e < entries_.mass.size(); ++e) out(entries_.rows[e], entries_.cols[e]) = entries_.mass[e];
  return out;
}

SparsePlan Plan::entries() const {
  if (sparse_) return entries_;
  SparsePlan out;
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < cols_; ++j)
      if (dense_(i, j) > 0) {
        out.rows.push_back(i);
        out.cols.push_back(j);
        out.mass.push_back(dense_(i, j));
      }
  return out;
}

const Matrix& Plan::dense_storage() const {
  if (sparse_) throw InvalidArgument("Plan: a sparse plan has no dense array (dense() builds one)");
  return dense_;
}

void MatchOptions::validate(int num_features) const {
  if (reg && solver == MatchSolver::kExact) throw InvalidArgument("reg applies to the sinkhorn and quadratic solvers only");
  if (reg && !(std::isfinite(*reg) && *reg > 0)) throw InvalidArgument(fmt::format("reg must be finite and > 0, got {}", *reg));
  validate_alpha_beta(alpha.size() ? alpha : Vector::Ones(num_features), margin, num_features);
  exact.validate();
}

MatchResult match(const SampleSet& imitator, const SampleSet& demos, const MatchOptions& options) {
  options.validate(demos.num_features());
  const Vector alpha = options.alpha.size() ? options.alpha : Vector::Ones(demos.num_features());
  MatchResult out;
  out.solver = options.solver;
  if (options.solver == MatchSolver::kExact) {
    // arcs priced from the features, the plan kept sparse: no N x M storage
    detail::SparseMatch r = detail::exact_sparse_match(imitator, demos, alpha, options.margin, options.sense, options.exact,
                                                         options.dense_cost_bytes);
    out.value = out.objective = r.value;
    out.plan = Plan(imitator.size(), demos.size(), std::move(r.plan));
    out.row_dual = std::move(r.row_dual);
    out.col_dual = std::move(r.col_dual);
    out.marginal_error = r.marginal_error;
    out.status = r.status;
    if (r.status != ot::Status::kOptimal) out.message = "network simplex: pivot limit reached";
    out.iterations = r.iterations;
    out.seconds = r.seconds;
    return out;
  }
  const auto start = std::chrono::steady_clock::now();
  out.cost = subdominance_matrix(imitator, demos, alpha, options.margin, options.sense);
  const Matrix& cost = out.cost;
  ot::TransportResult r;
  if (options.solver == MatchSolver::kSinkhorn) {
    ot::SinkhornOptions o;
    o.epsilon = options.sinkhorn_epsilon();
    r = ot::solve_sinkhorn(imitator.weights(), demos.weights(), cost, o);
  } else {
    ot::QuadraticOptions o;
    o.lambda = options.quadratic_lambda();
    r = ot::solve_quadratic(imitator.weights(), demos.weights(), cost, o);
  }
  out.value = r.value;
  out.objective = r.objective;
  out.plan = Plan(std::move(r.plan));
  out.row_dual = std::move(r.row_dual);
  out.col_dual = std::move(r.col_dual);
  out.marginal_error = r.marginal_error;
  out.status = r.status;
  if (r.status != ot::Status::kOptimal) out.message = r.message;
  out.iterations = r.iterations;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

SubdominanceGradient subdominance_gradient(const SampleSet& imitator, const SampleSet& demos, const Plan& plan,
                                           const Vector& alpha, double beta, Sense sense, const Vector& scale) {
  require_same_features(imitator, demos);
  const int k = demos.num_features();
  validate_alpha_beta(alpha, beta, k);
  if (scale.size() != 0 && scale.size() != k)
    throw InvalidArgument(fmt::format("subdominance_gradient: scale has {} entries for {} features", scale.size(), k));
  if (plan.rows() != imitator.size() || plan.cols() != demos.size())
    throw InvalidArgument(fmt::format("subdominance_gradient: a {} x {} plan for {} imitator samples and {} demonstrations",
                                      plan.rows(), plan.cols(), imitator.size(), demos.size()));
  const Vector s = scale.size() ? scale : Vector::Ones(k);
  const double sign = sense == Sense::kCost ? 1.0 : -1.0;  // d = sign (f(imitator) - f(demo)), scaled
  const Matrix& x = imitator.features();
  const Matrix& y = demos.features();
  SubdominanceGradient g{Matrix::Zero(imitator.size(), k), Matrix::Zero(demos.size(), k), Vector::Zero(k)};
  const SparsePlan entries = plan.entries();
  for (std::size_t e = 0; e < entries.mass.size(); ++e) {
    const int i = entries.rows[e], j = entries.cols[e];
    const double gamma = entries.mass[e];
    if (!(gamma > 0)) continue;
    for (int f = 0; f < k; ++f) {
      const double d = sense == Sense::kCost ? s[f] * (x(i, f) - y(j, f)) : s[f] * (y(j, f) - x(i, f));
      if (!(alpha[f] * d + beta > 0)) continue;
      g.alpha[f] += gamma * d;
      const double w = gamma * alpha[f] * s[f] * sign;
      g.imitator(i, f) += w;
      g.demos(j, f) -= w;
    }
  }
  return g;
}

}  // namespace psd::dominance
