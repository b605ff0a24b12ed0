#pragma once
// Result of an optimal-transport solve, shared by every solver in psd::ot.
#include <chrono>
#include <string>

#include "psd/core/types.hpp"

namespace psd::ot {

enum class Status {
  kOptimal,         // solved to the solver's optimality criterion
  kIterationLimit,  // the exact solver stopped at max_iterations pivots: the plan is feasible but maybe not optimal
  kNotConverged,    // a regularised solver (Sinkhorn, quadratic) stopped at max_iterations or stalled before its
                    // tolerance: the plan's marginals are off by marginal_error
};
std::string to_string(Status status);

struct TransportResult {
  double value = 0;           // <gamma, C>: the transport cost of the plan
  double objective = 0;       // value plus the regularisation term (== value for exact OT)
  Matrix plan;                // N x M coupling gamma (rows: source a, columns: target b)
  Vector row_dual;            // exact OT: f with f_i + g_j <= C_ij, sum a f + sum b g = value
  Vector col_dual;            // exact OT: g (see row_dual); regularised: solver's dual variables
  double marginal_error = 0;  // max over rows and columns of |plan marginal - given marginal|
  Status status = Status::kOptimal;
  std::string message;
  long iterations = 0;  // pivots (exact), sweeps (Sinkhorn), Newton / gradient steps (quadratic)
  double seconds = 0;
  std::string brief() const;  // one-line summary for logs
};

// max |plan.rowwise().sum() - a| and |plan.colwise().sum() - b|.
double marginal_error(const Matrix& plan, const Vector& a, const Vector& b);

// Completes a regularised solve whose plan and status are set: value
// <plan, C>, objective = value + regularization, duals f and g, marginal
// error, a message naming `solver`, and seconds since `start`.
void finish_regularized(TransportResult& result, const char* solver, const Vector& a, const Vector& b,
                        const MatrixRef& cost, Vector f, Vector g, double regularization,
                        std::chrono::steady_clock::time_point start);

// Throws InvalidArgument unless a (N), b (M) are finite, non-negative, have
// positive sums equal within 1e-9 relative, and cost is an N x M finite matrix.
void validate_transport_inputs(const Vector& a, const Vector& b, const MatrixRef& cost, const char* who);

}  // namespace psd::ot
