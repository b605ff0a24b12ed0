#pragma once
// One-sided regularised transport of eq. (9): only the demonstration marginal
// b is fixed; the imitator distribution p = gamma 1 is free and learned.
//   min_{gamma >= 0} <gamma, C> + lambda * Reg(gamma)   s.t.  gamma^T 1 = b
// with Reg = ||gamma 1||^2 (kImitatorMarginal, the L2 norm of the imitator
// distribution used in Section 4.2) or ||gamma||_F^2 (kPlan).
#include <string>
#include <string_view>

#include "psd/ot/transport_result.hpp"

namespace psd::ot {

enum class OneSidedRegularizer { kImitatorMarginal, kPlan };
std::string to_string(OneSidedRegularizer r);
OneSidedRegularizer parse_one_sided_regularizer(std::string_view text);  // "marginal" | "plan"

struct OneSidedOptions {
  double lambda = 1e-3;  // regularisation weight, > 0
  OneSidedRegularizer regularizer = OneSidedRegularizer::kImitatorMarginal;
  long max_iterations = 200000;  // accelerated projected-gradient steps (kImitatorMarginal)
  double tolerance = 1e-10;      // stop when the Frank-Wolfe gap <= tolerance * (1 + |objective|)
  void validate() const;
};

struct OneSidedResult {
  TransportResult transport;  // plan (N x M), value <gamma, C>, objective incl. lambda * Reg
  Vector imitator;            // p = gamma 1, the learned imitator distribution (N)
  double optimality_gap = 0;  // certified upper bound on objective - optimum (Frank-Wolfe gap)
};

// Column marginal b (M), cost C (N x M). kPlan is solved exactly column by
// column (projection onto a scaled simplex, O(N log N) per column).
// kImitatorMarginal uses FISTA with exact projections, so the constraints
// hold to rounding at every step, and stops on a certified optimality gap.
// One FISTA momentum step with adaptive restart: returns the coefficient c
// of the extrapolation y = x + c (x - x_prev) and advances t
// (t' = (1 + sqrt(1 + 4 t^2)) / 2, c = (t - 1) / t'). A restart resets t to 1
// and returns 0, so y = x. Exposed for its test.
double fista_momentum(double& t, bool restart);

OneSidedResult solve_one_sided(const Vector& b, const Matrix& cost, const OneSidedOptions& options = {});

}  // namespace psd::ot
