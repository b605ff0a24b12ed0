// Entropic OT by Sinkhorn scaling in the kernel form, stabilised by absorption
// and epsilon-scaling (Schmitzer 2019, "Stabilized sparse scaling algorithms
// for entropy regularized transport problems", without kernel truncation):
//   gamma_ij = u_i K_ij v_j,   K_ij = exp((f_i + g_j - C_ij) / eps).
// The duals f, g absorb eps log u and eps log v whenever a scaling grows past
// kAbsorb, so K and the scalings stay in floating-point range. Epsilon starts
// at the cost's range and shrinks by kEpsilonFactor per stage down to the
// target, each stage warm-started from the previous duals. A stage whose
// sweeps converge too slowly (small eps against the cost's range) is
// finished by Newton's method on the dual (sinkhorn_newton.hpp), and once one
// is, the later stages start with Newton. If a row or column of the kernel
// still underflows to zero, the solve continues with log-sum-exp sweeps on
// the duals (slower, always finite).
#include "psd/ot/sinkhorn.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "psd/core/error.hpp"
#include "sinkhorn_newton.hpp"

namespace psd::ot {

namespace {

constexpr double kAbsorb = 1e50;          // absorb a scaling into the duals beyond this (or below 1 / this)
constexpr double kEpsilonFactor = 0.1;    // epsilon of the next stage
constexpr double kStageTolerance = 1e-4;  // marginal error that ends a stage before the last
constexpr int kCheckEvery = 10;           // sweeps between marginal checks
// Newton on the dual takes over a stage after kNewtonAfter sweeps if the
// observed rate predicts more than kNewtonWorth further sweeps (a Newton step
// costs about ten sweeps on a sparse plan)
constexpr long kNewtonAfter = 20;
constexpr double kNewtonWorth = 150;

// Log-domain sweeps from duals (f, g): the fallback. Returns the row marginal
// error after the last sweep (columns are exact after a g update).
double log_domain_sweeps(const Vector& a, const Vector& b, const MatrixRef& cost, double eps, double tolerance,
                         long budget, long& iterations, Vector& f, Vector& g) {
  const Eigen::Index n = a.size(), m = b.size();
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
  double err = INFINITY;
  for (long it = 0; it < budget; ++it) {
    for (Eigen::Index i = 0; i < n; ++i) f[i] = a[i] > 0 ? eps * (std::log(a[i]) - row_lse(i)) : -INFINITY;
    for (Eigen::Index j = 0; j < m; ++j) g[j] = b[j] > 0 ? eps * (std::log(b[j]) - col_lse(j)) : -INFINITY;
    ++iterations;
    err = 0;
    for (Eigen::Index i = 0; i < n; ++i)
      if (a[i] > 0) err = std::max(err, std::abs(std::exp(f[i] / eps + row_lse(i)) - a[i]));
    if (err <= tolerance) break;
  }
  return err;
}

}  // namespace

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
  const double target = options.epsilon;
  TransportResult result;
  result.status = Status::kNotConverged;

  // duals start at the cost's minimum, so the first kernel lies in [exp(-1), 1]
  const double c_min = cost.minCoeff(), c_max = cost.maxCoeff();
  Vector f = Vector::Constant(n, c_min), g = Vector::Zero(m);
  const Eigen::Array<bool, Eigen::Dynamic, 1> row_on = a.array() > 0, col_on = b.array() > 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!row_on[i]) f[i] = -INFINITY;
  for (Eigen::Index j = 0; j < m; ++j)
    if (!col_on[j]) g[j] = -INFINITY;

  Matrix kernel(n, m);
  Vector u(n), v(m), kv(n), ktu(m);
  const auto build_kernel = [&](double eps) {
    // rows or columns of zero mass have -inf duals: exp gives exact zeros
    // (row by row: a replicate() expression here runs ten times slower)
    const double inv = 1 / eps;
    for (Eigen::Index i = 0; i < n; ++i) kernel.row(i) = ((g.transpose().array() + f[i] - cost.row(i).array()) * inv).exp();
  };
  const auto absorb = [&](double eps) {
    for (Eigen::Index i = 0; i < n; ++i)
      if (row_on[i]) f[i] += eps * std::log(u[i]);
    for (Eigen::Index j = 0; j < m; ++j)
      if (col_on[j]) g[j] += eps * std::log(v[j]);
  };

  long iterations = 0;
  double eps = std::max(target, c_max - c_min);
  bool fallback = false, at_target = false, used_newton = false;  // at_target: the err below was measured at the target epsilon
  double err = INFINITY;
  bool newton_mode = false;  // a stage's sweeps were slow and Newton finished it: later stages start with Newton
  for (bool last = eps <= target; iterations < options.max_iterations; last = eps <= target) {
    const double stage_tolerance = last ? options.tolerance : std::max(options.tolerance, kStageTolerance);
    u = row_on.cast<double>();
    v = col_on.cast<double>();
    // Newton on the dual from the current duals (in f, g) to this stage's tolerance
    const auto newton = [&] {
      const long before = iterations;
      err = detail::newton_dual_ascent(a, b, cost, eps, stage_tolerance, options.max_iterations - iterations,
                                       iterations, f, g);
      used_newton = used_newton || iterations > before;  // (it declines a dense plan)
      return err <= stage_tolerance;
    };
    if (newton_mode) {
      if (newton()) {
        if (last) {
          at_target = true;
          break;
        }
        eps = std::max(target, eps * kEpsilonFactor);
        continue;
      }
      newton_mode = false;  // a stall: this stage goes on with sweeps
    }
    build_kernel(eps);
    // over-relaxation (Thibault, Chizat, Dossal & Papadakis 2017): u <- u (a / K v / u)^omega.
    // omega starts at 1 (plain Sinkhorn), whose observed rate r sets
    // omega = 2 / (1 + sqrt(1 - r)) as for SOR; any rise of the error resets it to 1.
    double omega = 1, previous_err = INFINITY, rate = 1;
    int plain_checks = 0;
    bool newton_tried = false;
    for (long sweep = 1; iterations < options.max_iterations; ++sweep) {
      kv.noalias() = kernel * v;
      if (((kv.array() <= 0) && row_on).any()) { fallback = true; break; }
      if (omega == 1) u = (a.array() / kv.array()).matrix();
      else
        for (Eigen::Index i = 0; i < n; ++i) u[i] = row_on[i] ? u[i] * std::pow(a[i] / kv[i] / u[i], omega) : 0.0;
      ktu.noalias() = kernel.transpose() * u;
      if (((ktu.array() <= 0) && col_on).any()) { fallback = true; break; }
      if (omega == 1) v = (b.array() / ktu.array()).matrix();
      else
        for (Eigen::Index j = 0; j < m; ++j) v[j] = col_on[j] ? v[j] * std::pow(b[j] / ktu[j] / v[j], omega) : 0.0;
      for (Eigen::Index i = 0; i < n; ++i)
        if (!row_on[i]) u[i] = 0;
      for (Eigen::Index j = 0; j < m; ++j)
        if (!col_on[j]) v[j] = 0;
      ++iterations;
      if (sweep % kCheckEvery == 0 || iterations == options.max_iterations) {
        // columns are exact after the v update; the rows' error
        kv.noalias() = kernel * v;
        err = (u.array() * kv.array() - a.array()).abs().maxCoeff();
        if (!std::isfinite(err)) { fallback = true; break; }
        if (err <= stage_tolerance && (omega == 1 || (ktu.array() * v.array() - b.array()).abs().maxCoeff() <= stage_tolerance))
          break;  // (over-relaxed, the columns are not exact after the v update: check them too)
        // sweeps still needed at the rate of the last kCheckEvery
        const double step_rate = std::pow(err / previous_err, 1.0 / kCheckEvery);
        const double sweeps_left = step_rate < 1 ? std::log(stage_tolerance / err) / std::log(step_rate) : INFINITY;
        if (!newton_tried && sweep >= kNewtonAfter && std::isfinite(previous_err) && sweeps_left > kNewtonWorth) {
          // slow linear rate: Newton on the dual for the rest of this stage
          newton_tried = true;
          absorb(eps);
          u = row_on.cast<double>();
          v = col_on.cast<double>();
          if (newton()) {
            newton_mode = true;
            break;
          }
          build_kernel(eps);  // a stall: back to sweeps from Newton's duals
          omega = 1;
          previous_err = INFINITY;
          plain_checks = 0;
          continue;
        }
        if (err > previous_err) {
          omega = 1;
          plain_checks = 0;
        } else if (omega == 1 && std::isfinite(previous_err) && err > 0) {
          rate = std::pow(err / previous_err, 1.0 / kCheckEvery);
          if (++plain_checks >= 2 && rate < 1) omega = std::min(1.95, 2 / (1 + std::sqrt(1 - rate)));
        }
        previous_err = err;
      }
      double big = 0, small = INFINITY;
      for (Eigen::Index i = 0; i < n; ++i)
        if (row_on[i]) big = std::max(big, u[i]), small = std::min(small, u[i]);
      for (Eigen::Index j = 0; j < m; ++j)
        if (col_on[j]) big = std::max(big, v[j]), small = std::min(small, v[j]);
      if (big > kAbsorb || small < 1 / kAbsorb) {
        absorb(eps);
        build_kernel(eps);
        u = row_on.cast<double>();
        v = col_on.cast<double>();
      }
    }
    if (fallback) break;
    absorb(eps);
    if (last) {
      at_target = true;
      break;
    }
    eps = std::max(target, eps * kEpsilonFactor);
  }
  if (fallback) {
    // continue in the log domain at the target epsilon from the current duals
    err = log_domain_sweeps(a, b, cost, target, options.tolerance, options.max_iterations - iterations, iterations, f, g);
    at_target = true;
  }
  // an iteration limit hit in an earlier stage leaves a plan of a larger epsilon: not converged
  if (at_target && err <= options.tolerance) result.status = Status::kOptimal;
  result.iterations = iterations;

  result.plan.resize(n, m);
  double entropy_term = 0;
  Eigen::ArrayXd log_gamma(m);
  const Eigen::ArrayXd col_mask = col_on.cast<double>();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!row_on[i]) {
      result.plan.row(i).setZero();
      continue;
    }
    // columns of zero mass have g = -inf. Eigen's vectorised exp clamps its
    // argument at about -709 (giving 1e-308, not 0), so they are zeroed by
    // a 0/1 mask, and their log is made finite so that 0 * log is 0
    log_gamma = ((g.array() + f[i] - cost.row(i).transpose().array()) / target).max(-1e300);
    result.plan.row(i) = (log_gamma.exp() * col_mask).matrix().transpose();
    entropy_term += (result.plan.row(i).array().transpose() * (log_gamma - 1.0)).sum();
  }
  finish_regularized(result,
                     fallback      ? "sinkhorn (log-domain fallback)"
                     : used_newton ? "sinkhorn (Newton on the dual for the last digits)"
                                   : "sinkhorn",
                     a, b, cost, f, g,
                     target * entropy_term, start);
  return result;
}

}  // namespace psd::ot
