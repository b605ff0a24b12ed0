#pragma once
// Internal: eq. (8) solved exactly without storing the plan, for
// dominance::match's exact solver. When the N x M cost takes more than
// dense_cost_bytes the network simplex prices arcs from the features (eq. 7
// evaluated on the fly, bit for bit as subdominance_matrix): memory
// O((N + M) K), about K times the arithmetic of a dense solve per priced arc
// (for N = M = 10,000 a dense cost and plan would need 1.6 GB). Up to that
// it prices from a dense copy of the same costs: the same pivots and plan,
// faster, in N M doubles.
#include <cstddef>

#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"
#include "psd/dominance/match.hpp"
#include "psd/ot/exact.hpp"

namespace psd::dominance::detail {

struct SparseMatch {
  double value = 0;
  SparsePlan plan;    // entries in increasing (row, column) order
  Vector row_dual;    // f (imitator) and g (demonstrations) with f_i + g_j <= C_ij, a.f + b.g = value;
  Vector col_dual;    // rows and columns of zero weight get the largest value keeping f_i + g_j <= C_ij, as in solve_exact
  double marginal_error = 0;  // max |plan marginal - given marginal| (rounding of the masses)
  ot::Status status = ot::Status::kOptimal;
  long iterations = 0;  // network simplex pivots
  double seconds = 0;
};

SparseMatch exact_sparse_match(const SampleSet& imitator, const SampleSet& demos, const Vector& alpha, double beta, Sense sense,
                               const ot::ExactOptions& options, std::size_t dense_cost_bytes);

}  // namespace psd::dominance::detail
