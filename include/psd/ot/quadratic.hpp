#pragma once
// Quadratically regularised optimal transport (the paper's "MOSEK
// regularisation lambda"; Blondel, Seguy & Rolet 2018):
//   min_{gamma >= 0} <gamma, C> + lambda * ||gamma||_F^2  s.t. gamma 1 = a, gamma^T 1 = b.
#include "psd/ot/transport_result.hpp"

namespace psd::ot {

struct QuadraticOptions {
  double lambda = 1e-3;      // regularisation weight, > 0
  long max_iterations = 500; // semismooth Newton steps on the dual
  double tolerance = 1e-10;  // stop when the marginal error <= tolerance * (1 + max(a, b))
  void validate() const;
};

// Solves the smooth dual max_{f,g} a.f + b.g - sum_ij [f_i + g_j - C_ij]_+^2 / (4 lambda)
// by semismooth Newton with backtracking; gamma_ij = [f_i + g_j - C_ij]_+ / (2 lambda).
// Newton starts from the exact transport's duals (one network simplex solve)
// or from a dense plan, whichever has the larger dual value, so that on the
// sparse plans of a small lambda it needs a few steps. Each step is O(N M) for
// the active set and line search plus O(sum_i r_i^2 + min(N, M)^3) for the
// Schur complement of the Newton system (r_i: active entries of row i).
// Stops when the marginal error <= tolerance * (1 + max(a, b)) (kOptimal), or
// at max_iterations (kNotConverged, the marginals off by marginal_error).
TransportResult solve_quadratic(const Vector& a, const Vector& b, const MatrixRef& cost, const QuadraticOptions& options = {});

}  // namespace psd::ot
