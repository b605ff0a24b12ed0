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
#include "psd/core/interrupt.hpp"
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
    check_interrupt();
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

namespace {

// What one epsilon stage did.
struct StageOutcome {
  bool converged = false;        // its marginal error is within the stage's tolerance
  bool fell_back = false;        // the kernel underflowed (or the error became non-finite): the log domain takes over
  bool used_newton = false;      // Newton on the dual took at least one step
  bool newton_finished = false;  // Newton finished the stage: the next one starts with Newton
  double err = INFINITY;         // the marginal error last measured
};

// One solve's state across its epsilon stages: the duals (f, g), the kernel
// of the current stage, its scalings and the sweep count.
class SinkhornStages {
 public:
  SinkhornStages(const Vector& a, const Vector& b, const MatrixRef& cost, long max_iterations)
      : a_(a), b_(b), cost_(cost), max_iterations_(max_iterations), n_(a.size()), m_(b.size()),
        row_on_(a.array() > 0), col_on_(b.array() > 0), kernel_(n_, m_), u_(n_), v_(m_), kv_(n_), ktu_(m_) {
    // duals start at the cost's minimum, so the first kernel lies in [exp(-1), 1]
    f_ = Vector::Constant(n_, cost.minCoeff());
    g_ = Vector::Zero(m_);
    for (Eigen::Index i = 0; i < n_; ++i)
      if (!row_on_[i]) f_[i] = -INFINITY;
    for (Eigen::Index j = 0; j < m_; ++j)
      if (!col_on_[j]) g_[j] = -INFINITY;
  }

  // Runs the stage of `eps` to `tolerance` from the current duals, with
  // Newton first when the previous stage ended with Newton; the duals carry
  // the stage's result (the scalings absorbed) unless it fell back.
  StageOutcome run_stage(double eps, double tolerance, bool newton_first) {
    StageOutcome out;
    reset_scalings();
    if (newton_first) {
      if (newton(eps, tolerance, out)) {
        out.newton_finished = true;
        out.converged = true;
        return out;
      }
      // a stall: this stage goes on with sweeps
    }
    sweeps(eps, tolerance, out);
    if (out.fell_back) return out;
    absorb(eps);
    out.converged = out.err <= tolerance;
    return out;
  }

  // After a fall-back: log-domain sweeps at `eps` from the current duals to
  // `tolerance` or the iteration limit; returns the row marginal error.
  double log_domain(double eps, double tolerance) {
    return log_domain_sweeps(a_, b_, cost_, eps, tolerance, max_iterations_ - iterations_, iterations_, f_, g_);
  }

  long iterations() const { return iterations_; }
  const Vector& f() const { return f_; }
  const Vector& g() const { return g_; }
  const Eigen::Array<bool, Eigen::Dynamic, 1>& row_on() const { return row_on_; }
  const Eigen::Array<bool, Eigen::Dynamic, 1>& col_on() const { return col_on_; }

 private:
  void reset_scalings() {
    u_ = row_on_.cast<double>();
    v_ = col_on_.cast<double>();
  }

  void build_kernel(double eps) {
    // rows or columns of zero mass have -inf duals: exp gives exact zeros
    // (row by row: a replicate() expression here runs ten times slower)
    const double inv = 1 / eps;
    for (Eigen::Index i = 0; i < n_; ++i) kernel_.row(i) = ((g_.transpose().array() + f_[i] - cost_.row(i).array()) * inv).exp();
  }

  void absorb(double eps) {
    for (Eigen::Index i = 0; i < n_; ++i)
      if (row_on_[i]) f_[i] += eps * std::log(u_[i]);
    for (Eigen::Index j = 0; j < m_; ++j)
      if (col_on_[j]) g_[j] += eps * std::log(v_[j]);
  }

  // Newton on the dual from the current duals (in f, g) to `tolerance`;
  // whether it got there.
  bool newton(double eps, double tolerance, StageOutcome& out) {
    const long before = iterations_;
    out.err = detail::newton_dual_ascent(a_, b_, cost_, eps, tolerance, max_iterations_ - iterations_, iterations_, f_, g_);
    out.used_newton = out.used_newton || iterations_ > before;  // (it declines a dense plan)
    return out.err <= tolerance;
  }

  // Scaling sweeps on the kernel of `eps` until `tolerance`, the iteration
  // limit, an underflow, or Newton finishing the stage.
  void sweeps(double eps, double tolerance, StageOutcome& out) {
    build_kernel(eps);
    // over-relaxation (Thibault, Chizat, Dossal & Papadakis 2017): u <- u (a / K v / u)^omega.
    // omega starts at 1 (plain Sinkhorn), whose observed rate r sets
    // omega = 2 / (1 + sqrt(1 - r)) as for SOR; any rise of the error resets it to 1.
    double omega = 1, previous_err = INFINITY, rate = 1;
    int plain_checks = 0;
    bool newton_tried = false;
    for (long sweep = 1; iterations_ < max_iterations_; ++sweep) {
      kv_.noalias() = kernel_ * v_;
      if (((kv_.array() <= 0) && row_on_).any()) { out.fell_back = true; return; }
      if (omega == 1) u_ = (a_.array() / kv_.array()).matrix();
      else
        for (Eigen::Index i = 0; i < n_; ++i) u_[i] = row_on_[i] ? u_[i] * std::pow(a_[i] / kv_[i] / u_[i], omega) : 0.0;
      ktu_.noalias() = kernel_.transpose() * u_;
      if (((ktu_.array() <= 0) && col_on_).any()) { out.fell_back = true; return; }
      if (omega == 1) v_ = (b_.array() / ktu_.array()).matrix();
      else
        for (Eigen::Index j = 0; j < m_; ++j) v_[j] = col_on_[j] ? v_[j] * std::pow(b_[j] / ktu_[j] / v_[j], omega) : 0.0;
      for (Eigen::Index i = 0; i < n_; ++i)
        if (!row_on_[i]) u_[i] = 0;
      for (Eigen::Index j = 0; j < m_; ++j)
        if (!col_on_[j]) v_[j] = 0;
      ++iterations_;
      if (sweep % kCheckEvery == 0 || iterations_ == max_iterations_) {
        // columns are exact after the v update; the rows' error
        kv_.noalias() = kernel_ * v_;
        out.err = (u_.array() * kv_.array() - a_.array()).abs().maxCoeff();
        if (!std::isfinite(out.err)) { out.fell_back = true; return; }
        if (out.err <= tolerance && (omega == 1 || (ktu_.array() * v_.array() - b_.array()).abs().maxCoeff() <= tolerance))
          return;  // (over-relaxed, the columns are not exact after the v update: check them too)
        // sweeps still needed at the rate of the last kCheckEvery
        const double step_rate = std::pow(out.err / previous_err, 1.0 / kCheckEvery);
        const double sweeps_left = step_rate < 1 ? std::log(tolerance / out.err) / std::log(step_rate) : INFINITY;
        if (!newton_tried && sweep >= kNewtonAfter && std::isfinite(previous_err) && sweeps_left > kNewtonWorth) {
          // slow linear rate: Newton on the dual for the rest of this stage
          newton_tried = true;
          absorb(eps);
          reset_scalings();
          if (newton(eps, tolerance, out)) {
            out.newton_finished = true;
            return;
          }
          build_kernel(eps);  // a stall: back to sweeps from Newton's duals
          omega = 1;
          previous_err = INFINITY;
          plain_checks = 0;
          continue;
        }
        if (out.err > previous_err) {
          omega = 1;
          plain_checks = 0;
        } else if (omega == 1 && std::isfinite(previous_err) && out.err > 0) {
          rate = std::pow(out.err / previous_err, 1.0 / kCheckEvery);
          if (++plain_checks >= 2 && rate < 1) omega = std::min(1.95, 2 / (1 + std::sqrt(1 - rate)));
        }
        previous_err = out.err;
      }
      double big = 0, small = INFINITY;
      for (Eigen::Index i = 0; i < n_; ++i)
        if (row_on_[i]) big = std::max(big, u_[i]), small = std::min(small, u_[i]);
      for (Eigen::Index j = 0; j < m_; ++j)
        if (col_on_[j]) big = std::max(big, v_[j]), small = std::min(small, v_[j]);
      if (big > kAbsorb || small < 1 / kAbsorb) {
        absorb(eps);
        build_kernel(eps);
        reset_scalings();
      }
    }
  }

  const Vector& a_;
  const Vector& b_;
  const MatrixRef& cost_;
  const long max_iterations_;
  const Eigen::Index n_, m_;
  const Eigen::Array<bool, Eigen::Dynamic, 1> row_on_, col_on_;
  Vector f_, g_;
  Matrix kernel_;
  Vector u_, v_, kv_, ktu_;
  long iterations_ = 0;
};

}  // namespace

TransportResult solve_sinkhorn(const Vector& a, const Vector& b, const MatrixRef& cost, const SinkhornOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  validate_transport_inputs(a, b, cost, "solve_sinkhorn");
  const Eigen::Index n = a.size(), m = b.size();
  const double target = options.epsilon;
  TransportResult result;
  result.status = Status::kNotConverged;

  // epsilon from the cost's range down to the target by kEpsilonFactor, each
  // stage from the previous one's duals
  SinkhornStages stages(a, b, cost, options.max_iterations);
  double eps = std::max(target, cost.maxCoeff() - cost.minCoeff());
  bool fell_back = false, used_newton = false, at_target = false;  // at_target: err was measured at the target epsilon
  bool newton_first = false;
  double err = INFINITY;
  while (stages.iterations() < options.max_iterations) {
    const bool last = eps <= target;
    const StageOutcome stage =
        stages.run_stage(eps, last ? options.tolerance : std::max(options.tolerance, kStageTolerance), newton_first);
    used_newton = used_newton || stage.used_newton;
    err = stage.err;
    if (stage.fell_back) {
      fell_back = true;
      break;
    }
    if (last) {
      at_target = true;
      break;
    }
    newton_first = stage.newton_finished;
    eps = std::max(target, eps * kEpsilonFactor);
  }
  if (fell_back) {
    // continue in the log domain at the target epsilon from the current duals
    err = stages.log_domain(target, options.tolerance);
    at_target = true;
  }
  const Vector& f = stages.f();
  const Vector& g = stages.g();
  // an iteration limit hit in an earlier stage leaves a plan of a larger epsilon: not converged
  if (at_target && err <= options.tolerance) result.status = Status::kOptimal;
  result.iterations = stages.iterations();

  result.plan.resize(n, m);
  double entropy_term = 0;
  Eigen::ArrayXd log_gamma(m);
  const Eigen::ArrayXd col_mask = stages.col_on().cast<double>();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!stages.row_on()[i]) {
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
                     fell_back     ? "sinkhorn (log-domain fallback)"
                     : used_newton ? "sinkhorn (Newton on the dual for the last digits)"
                                   : "sinkhorn",
                     a, b, cost, f, g,
                     target * entropy_term, start);
  return result;
}

}  // namespace psd::ot
