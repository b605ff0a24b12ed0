#pragma once
// Entropic optimal transport (Cuturi 2013):
//   min <gamma, C> + epsilon * sum_ij gamma_ij (log gamma_ij - 1)  s.t. marginals a, b,
// by Sinkhorn scaling in the kernel form with absorption of large scalings
// into the duals and epsilon-scaling (Schmitzer 2019, without kernel
// truncation). When a stage's observed rate predicts more than 150 further
// sweeps and its plan is sparse (small eps against the cost's range),
// Newton's method on the dual (Brauer et al. 2017) finishes that stage, and
// the later stages start with it. Log-sum-exp sweeps only as the fallback
// when the kernel underflows.
#include "psd/ot/transport_result.hpp"

namespace psd::ot {

struct SinkhornOptions {
  double epsilon = 1e-2;       // entropic regularisation, > 0 (smaller: closer to exact OT, slower)
  long max_iterations = 10000; // full (row + column) sweeps and Newton steps over all epsilon stages
  double tolerance = 1e-9;     // stop when the marginal error (max abs) <= tolerance: the rows' after a sweep
                               // (columns are exact then), checked every 10 sweeps; both after a Newton step
  void validate() const;
};

// Returns the entropic plan, value = <gamma, C>, objective = the regularised
// objective above, and the dual potentials (row_dual f, col_dual g) with
// gamma_ij = exp((f_i + g_j - C_ij) / epsilon). O(N M) per sweep (two
// matrix-vector products on the stored kernel); a Newton step costs a few
// O(N M) plan evaluations plus a sparse factorisation of an M x M matrix
// (dense, O(M^3), when it fills in). Memory: the kernel and up to three
// N x M plans while Newton runs.
TransportResult solve_sinkhorn(const Vector& a, const Vector& b, const MatrixRef& cost, const SinkhornOptions& options = {});

}  // namespace psd::ot
