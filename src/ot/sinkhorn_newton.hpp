#pragma once
// Newton's method on the dual of entropic OT (internal to solve_sinkhorn).
#include "psd/core/types.hpp"

namespace psd::ot::detail {

// Maximises the dual D(f, g) = <a, f> + <b, g> - eps sum_ij exp((f_i + g_j - C_ij) / eps)
// from (f, g), in place (Brauer, Clason, Lorenz & Wirth 2017, "A
// Sinkhorn-Newton method for entropic optimal transport"): a few Sinkhorn
// sweeps on the plan, then Newton steps. The Hessian's plan is sparsified
// (entries below max(1e-12, min(1e-6, tolerance / 100)) of their row's mass
// dropped), its Schur complement on g solved by sparse LDLT (dense Cholesky
// when it fills in), with a 1e-10 relative Levenberg-Marquardt ridge; the
// step is capped at 4 eps per dual, then backtracked (Armijo) or doubled
// while D still rises steeply. Gradient and objective use the full plan.
// Rows or columns of zero mass (dual -inf) are left out. Each step costs a
// few O(N M) plan evaluations plus the factorisation.
//
// Returns at once, changing nothing, when the plan is too dense for a sparse
// Hessian (over 10 % of entries kept: Sinkhorn's sweeps are cheap there).
// Stops when both marginals are within `tolerance` (max abs), after `budget`
// iterations (sweeps and steps, added to `iterations`), when no step
// increases D, or after 20 steps without a 10 % fall of the error. Returns
// the final max marginal error (rows and columns).
double newton_dual_ascent(const Vector& a, const Vector& b, const MatrixRef& cost, double eps, double tolerance,
                          long budget, long& iterations, Vector& f, Vector& g);

}  // namespace psd::ot::detail
