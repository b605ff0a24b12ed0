#pragma once
// Exact discrete optimal transport, eq. (3) of the paper:
//   OT_C(a, b) = min_{gamma >= 0} <gamma, C>  s.t.  gamma 1 = a,  gamma^T 1 = b.
#include "psd/ot/transport_result.hpp"

namespace psd::ot {

struct ExactOptions {
  long max_iterations = 200'000'000;  // network simplex pivots and potential refreshes before giving up (kIterationLimit)
  int block_size = 0;                 // pricing block (arcs scanned per candidate); 0 = automatic
  void validate() const;
};

// Solves eq. (3) exactly with a dense transportation network simplex (psd's
// own; see src/ot/network_simplex.cpp). a: N weights, b: M weights (same
// total), cost: N x M. Rows / columns of zero weight are dropped before the
// solve and get zero plan rows / columns. Returns the plan, its value and the
// dual potentials (row_dual f, col_dual g) certifying optimality.
// O(N M) per full pricing pass; 1000 x 1000 subdominance costs take 30-130 ms
// (docs/performance.md). dominance::match (exact) solves eq. (8)
// without the N x M matrices.
TransportResult solve_exact(const Vector& a, const Vector& b, const MatrixRef& cost, const ExactOptions& options = {});

}  // namespace psd::ot
