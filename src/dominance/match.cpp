#include "psd/dominance/match.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "psd/core/error.hpp"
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

void MatchOptions::validate(int num_features) const {
  if (reg && solver == MatchSolver::kExact) throw InvalidArgument("reg applies to the sinkhorn and quadratic solvers only");
  if (reg && !(std::isfinite(*reg) && *reg > 0)) throw InvalidArgument(fmt::format("reg must be finite and > 0, got {}", *reg));
  validate_alpha_beta(alpha.size() ? alpha : Vector::Ones(num_features), margin, num_features);
}

MatchResult match(const SampleSet& imitator, const SampleSet& demos, const MatchOptions& options) {
  options.validate(demos.num_features());
  const Vector alpha = options.alpha.size() ? options.alpha : Vector::Ones(demos.num_features());
  MatchResult out;
  out.solver = options.solver;
  if (options.solver == MatchSolver::kExact) {
    // arcs priced from the features, the plan kept sparse: no N x M storage
    SparseMatchedSubdominance r = matched_subdominance_sparse(imitator, demos, alpha, options.margin, options.sense);
    out.value = out.objective = r.value;
    out.sparse_plan = std::move(r.plan);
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
  const Matrix cost = subdominance_matrix(imitator, demos, alpha, options.margin, options.sense);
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
  out.dense_plan = std::move(r.plan);
  out.row_dual = std::move(r.row_dual);
  out.col_dual = std::move(r.col_dual);
  out.marginal_error = r.marginal_error;
  out.status = r.status;
  if (r.status != ot::Status::kOptimal) out.message = r.message;
  out.iterations = r.iterations;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace psd::dominance
