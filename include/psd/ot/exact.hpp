#pragma once
// Exact discrete optimal transport, eq. (3) of the paper:
//   OT_C(a, b) = min_{gamma >= 0} <gamma, C>  s.t.  gamma 1 = a,  gamma^T 1 = b.
#include <vector>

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

// B independent instances of eq. (3) at once, the workload of many small
// matchings (Algorithm 1's, one per policy update). Problem p has weights
// a.row(p) (N) and b.row(p) (M) and the N x M cost made of rows
// [p N, (p + 1) N) of `costs`: the B costs stacked, a (B N) x M matrix, which
// is how a C-contiguous B x N x M array lies in memory (read in place). a and
// b are B x N and B x M. Each problem is solve_exact(.., options); they run on
// psd's work queue (psd/core/parallel.hpp) with `jobs` workers (0: this
// process's share of the cores), and results[p] is problem p's whatever the
// worker count. An invalid problem throws InvalidArgument naming its index
// (the lowest such); an installed interrupt check (psd/core/interrupt.hpp)
// stops it with Interrupted, within the calling thread's solve and before
// the next problem. Time: the sum of the B solves divided by the workers.
std::vector<TransportResult> solve_exact_batch(const MatrixRef& a, const MatrixRef& b, const MatrixRef& costs,
                                               const ExactOptions& options = {}, int jobs = 0);

}  // namespace psd::ot
