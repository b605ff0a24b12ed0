// Log-domain Sinkhorn (Cuturi 2013; stabilised as in Schmitzer 2019): the
// potentials are updated with log-sum-exp so small epsilon does not underflow.
#include "psd/ot/sinkhorn.hpp"

#include <chrono>
#include <cmath>

#include "psd/core/error.hpp"

namespace psd::ot {

void SinkhornOptions::validate() const {
  if (!(epsilon > 0) || !std::isfinite(epsilon)) throw InvalidArgument("SinkhornOptions.epsilon must be > 0, got " + std::to_string(epsilon));
  if (max_iterations < 1) throw InvalidArgument("SinkhornOptions.max_iterations must be >= 1, got " + std::to_string(max_iterations));
  if (!(tolerance > 0)) throw InvalidArgument("SinkhornOptions.tolerance must be > 0, got " + std::to_string(tolerance));
}

TransportResult solve_sinkhorn(const Vector& a, const Vector& b, const MatrixRef& cost, const SinkhornOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  validate_transport_inputs(a, b, cost, "solve_sinkhorn");
  const Eigen::Index n = a.size(), m = b.size();
  const double eps = options.epsilon;
  // log marginals; zero-mass entries get -inf and a zero plan row/column
  Vector log_a = a.array().log(), log_b = b.array().log();
  Vector f = Vector::Zero(n), g = Vector::Zero(m);
  Vector row(m), col(n);
  TransportResult result;
  result.status = Status::kNotConverged;

  auto row_lse = [&](Eigen::Index i) {  // log sum_j exp((g_j - C_ij) / eps)
    double mx = -INFINITY;
    for (Eigen::Index j = 0; j < m; ++j) mx = std::max(mx, (g[j] - cost(i, j)) / eps);
    double s = 0;
    for (Eigen::Index j = 0; j < m; ++j) s += std::exp((g[j] - cost(i, j)) / eps - mx);
    return mx + std::log(s);
  };
  auto col_lse = [&](Eigen::Index j) {
    double mx = -INFINITY;
    for (Eigen::Index i = 0; i < n; ++i) mx = std::max(mx, (f[i] - cost(i, j)) / eps);
    double s = 0;
    for (Eigen::Index i = 0; i < n; ++i) s += std::exp((f[i] - cost(i, j)) / eps - mx);
    return mx + std::log(s);
  };

  for (long it = 1; it <= options.max_iterations; ++it) {
    for (Eigen::Index i = 0; i < n; ++i) f[i] = a[i] > 0 ? eps * (log_a[i] - row_lse(i)) : -INFINITY;
    for (Eigen::Index j = 0; j < m; ++j) g[j] = b[j] > 0 ? eps * (log_b[j] - col_lse(j)) : -INFINITY;
    result.iterations = it;
    // columns are exact after the g update; check the rows
    double err = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (a[i] == 0) continue;
      err = std::max(err, std::abs(std::exp(f[i] / eps + row_lse(i)) - a[i]));
    }
    if (err <= options.tolerance) {
      result.status = Status::kOptimal;
      break;
    }
  }

  result.plan.resize(n, m);
  double entropy_term = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      const double log_gamma = (f[i] + g[j] - cost(i, j)) / eps;
      const double gamma = std::isfinite(log_gamma) ? std::exp(log_gamma) : 0.0;
      result.plan(i, j) = gamma;
      if (gamma > 0) entropy_term += gamma * (log_gamma - 1.0);
    }
  finish_regularized(result, "sinkhorn", a, b, cost, f, g, eps * entropy_term, start);
  return result;
}

}  // namespace psd::ot
