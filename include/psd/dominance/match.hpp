#pragma once
// The matched subdominance transport of eq. (8) behind `psd match`,
// `psd.match` and the evaluation: one entry point, one solver name parser,
// one validation, so that every front end gives the same numbers and the
// same errors.
#include <optional>
#include <string>
#include <string_view>

#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"
#include "psd/dominance/subdominance.hpp"
#include "psd/ot/transport_result.hpp"

namespace psd::dominance {

enum class MatchSolver {
  kExact,      // the network simplex on costs priced from the features: no N x M storage (matched_subdominance_sparse)
  kSinkhorn,   // entropic OT, epsilon = reg (default 0.01), on the stored N x M cost
  kQuadratic,  // min <gamma, C> + reg ||gamma||^2 (default 0.001, the paper's MOSEK lambda), on the stored cost
};
// "exact" | "sinkhorn" | "quadratic"; InvalidArgument "solver must be 'exact',
// 'sinkhorn' or 'quadratic', got '<text>'" otherwise
MatchSolver parse_match_solver(std::string_view text);
std::string to_string(MatchSolver solver);

struct MatchOptions {
  MatchSolver solver = MatchSolver::kExact;
  std::optional<double> reg;  // the regularised solvers' weight (above); not given for kExact
  Vector alpha;               // eq. (7)'s alpha, K entries > 0; empty: all ones
  double margin = 0;          // eq. (7)'s beta >= 0
  Sense sense = Sense::kCost;
  // InvalidArgument naming the option: reg given to the exact solver, reg <= 0,
  // alpha of another size than num_features or not > 0, margin < 0
  void validate(int num_features) const;
  double sinkhorn_epsilon() const { return reg.value_or(1e-2); }
  double quadratic_lambda() const { return reg.value_or(1e-3); }
};

struct MatchResult {
  MatchSolver solver = MatchSolver::kExact;
  double value = 0;      // <gamma, C>, eq. (8)'s objective at the plan
  double objective = 0;  // value plus the regularisation term (== value for kExact)
  // kExact: the plan's non-zero entries in increasing (row, column) order
  // (at most N + M - 1); the regularised solvers: the dense N x M plan in
  // `dense_plan` and `sparse_plan` empty.
  SparsePlan sparse_plan;
  Matrix dense_plan;
  Vector row_dual, col_dual;  // kExact: f, g with f_i + g_j <= C_ij (zero-weight rows and columns: the largest such value)
  double marginal_error = 0;  // max |plan marginal - given marginal| (kExact: rounding of the masses)
  ot::Status status = ot::Status::kOptimal;
  std::string message;        // why status is not kOptimal (empty otherwise)
  long iterations = 0;        // pivots (exact), sweeps (Sinkhorn), Newton steps (quadratic)
  double seconds = 0;
};

// Eq. (8) between the imitator (rows, weights a) and the demonstrations
// (columns, weights b), whose features must have the same names in the same
// order (io::aligned_imitator). Memory: O((N + M) K) for kExact, O(N M) for
// the regularised solvers. Throws InvalidArgument from options.validate().
MatchResult match(const SampleSet& imitator, const SampleSet& demos, const MatchOptions& options);

}  // namespace psd::dominance
