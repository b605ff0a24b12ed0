#pragma once
// The matched subdominance transport of eq. (8), once: `psd match`,
// `psd.match`, the evaluation, the certificates, Lava World and Algorithm 1's
// trainers all call dominance::match, with one solver name parser, one
// validation and one result (MatchResult with its Plan), so that every
// caller gives the same numbers and the same errors. Eq. (7)'s subgradient
// at a plan is subdominance_gradient, which psd.torch's backward calls.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"
#include "psd/dominance/subdominance.hpp"
#include "psd/ot/exact.hpp"
#include "psd/ot/transport_result.hpp"

namespace psd::dominance {

enum class MatchSolver {
  kExact,      // the network simplex on costs priced from the features: no N x M storage
  kSinkhorn,   // entropic OT, epsilon = reg (default 0.01), on the stored N x M cost
  kQuadratic,  // min <gamma, C> + reg ||gamma||^2 (default 0.001, the paper's MOSEK lambda), on the stored cost
};
// "exact" | "sinkhorn" | "quadratic"; InvalidArgument "solver must be 'exact',
// 'sinkhorn' or 'quadratic', got '<text>'" otherwise
MatchSolver parse_match_solver(std::string_view text);
std::string to_string(MatchSolver solver);

// A transport plan as its non-zero entries (row, column, mass); a basic
// optimal solution has at most N + M - 1 of them.
struct SparsePlan {
  std::vector<int> rows, cols;
  std::vector<double> mass;
};

// The coupling gamma of eq. (8): N imitator samples (rows) x M
// demonstrations (columns). The exact solver's is kept sparse (its non-zero
// entries, increasing (row, column)); the regularised solvers' dense.
class Plan {
 public:
  Plan() = default;
  Plan(int rows, int cols, SparsePlan entries);  // InvalidArgument for an entry outside the shape
  explicit Plan(Matrix dense);
  int rows() const { return rows_; }
  int cols() const { return cols_; }
  bool is_sparse() const { return sparse_; }
  // the N x M array (a sparse plan scattered into zeros). O(N M).
  Matrix dense() const;
  // the entries: a sparse plan's own, or a dense plan's non-zero entries in
  // increasing (row, column) order. O(entries), O(N M) for a dense plan.
  SparsePlan entries() const;
  // a dense plan's array without a copy; InvalidArgument for a sparse plan
  const Matrix& dense_storage() const;

 private:
  int rows_ = 0, cols_ = 0;
  bool sparse_ = false;
  SparsePlan entries_;  // sparse
  Matrix dense_;        // dense
};

struct MatchOptions {
  MatchSolver solver = MatchSolver::kExact;
  std::optional<double> reg;  // the regularised solvers' weight (above); not given for kExact
  ot::ExactOptions exact;     // the exact solver's pivot limit
  Vector alpha;               // eq. (7)'s alpha, K entries > 0; empty: all ones
  double margin = 0;          // eq. (7)'s beta >= 0
  Sense sense = Sense::kCost;
  // the exact solver prices arcs from a dense N x M copy of the cost when it
  // takes at most this many bytes (the same pivots and plan, faster), else
  // from the features in O((N + M) K) memory; default 64 MiB (2896^2 arcs)
  std::size_t dense_cost_bytes = std::size_t{64} << 20;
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
  Plan plan;             // kExact: sparse (at most N + M - 1 entries); the regularised solvers: dense N x M
  Matrix cost;           // the regularised solvers: the N x M subdominance cost they solved on; kExact: empty (none stored)
  Vector row_dual, col_dual;  // kExact: f, g with f_i + g_j <= C_ij (zero-weight rows and columns: the largest such value)
  double marginal_error = 0;  // max |plan marginal - given marginal| (kExact: rounding of the masses)
  ot::Status status = ot::Status::kOptimal;
  std::string message;        // why status is not kOptimal (empty otherwise)
  long iterations = 0;        // pivots (exact), sweeps (Sinkhorn), Newton steps (quadratic)
  double seconds = 0;
};

// Eq. (8) between the imitator (rows, weights a) and the demonstrations
// (columns, weights b), whose features must have the same names in the same
// order (io::aligned_imitator). Memory: kExact N M doubles up to
// options.dense_cost_bytes, O((N + M) K) above; O(N M) for the regularised
// solvers. Throws InvalidArgument from options.validate().
MatchResult match(const SampleSet& imitator, const SampleSet& demos, const MatchOptions& options);

// The subgradient of sum_ij gamma_ij subdom_{alpha,beta}(imitator_i, demo_j)
// (eq. 7 summed over the plan, the plan held fixed: by the envelope theorem
// a subgradient of eq. (8)'s value at an optimal plan) with respect to the
// imitator's features, the demonstrations' features and alpha. At a kink
// ([.]_+ at exactly zero) the term counts as inactive. `scale` (K entries,
// empty: ones) multiplies each feature difference first, as Algorithm 1's
// feature scale does: d_ijk = scale_k (f_k(imitator_i) - f_k(demo_j)) in
// cost sense (the other way in reward sense), active when alpha_k d_ijk +
// beta > 0. O(entries x K).
struct SubdominanceGradient {
  Matrix imitator;  // N x K
  Matrix demos;     // M x K
  Vector alpha;     // K
};
SubdominanceGradient subdominance_gradient(const SampleSet& imitator, const SampleSet& demos, const Plan& plan,
                                           const Vector& alpha, double beta, Sense sense, const Vector& scale = {});

}  // namespace psd::dominance
