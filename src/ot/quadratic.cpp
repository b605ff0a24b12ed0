// Quadratically regularised OT by semismooth Newton on its smooth dual
// (the dual of Blondel, Seguy & Rolet 2018, "Smooth and Sparse Optimal
// Transport"): concave, piecewise quadratic, with generalised Hessian given by
// the active set {f_i + g_j > C_ij}.
#include "psd/ot/quadratic.hpp"

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>

#include "psd/core/error.hpp"

namespace psd::ot {

void QuadraticOptions::validate() const {
  if (!(lambda > 0) || !std::isfinite(lambda)) throw InvalidArgument("QuadraticOptions.lambda must be > 0, got " + std::to_string(lambda));
  if (max_iterations < 1) throw InvalidArgument("QuadraticOptions.max_iterations must be >= 1, got " + std::to_string(max_iterations));
  if (!(tolerance > 0)) throw InvalidArgument("QuadraticOptions.tolerance must be > 0, got " + std::to_string(tolerance));
}

namespace {

struct DualPoint {
  double value;   // a.f + b.g - sum [f+g-C]_+^2 / (4 lambda)
  Vector grad_f;  // a - gamma 1
  Vector grad_g;  // b - gamma^T 1
};

DualPoint evaluate_dual(const Vector& a, const Vector& b, const Matrix& cost, double lambda, const Vector& f,
                        const Vector& g) {
  DualPoint p{a.dot(f) + b.dot(g), a, b};
  for (Eigen::Index i = 0; i < cost.rows(); ++i)
    for (Eigen::Index j = 0; j < cost.cols(); ++j) {
      const double s = f[i] + g[j] - cost(i, j);
      if (s <= 0) continue;
      p.value -= s * s / (4 * lambda);
      const double gamma = s / (2 * lambda);
      p.grad_f[i] -= gamma;
      p.grad_g[j] -= gamma;
    }
  return p;
}

}  // namespace

TransportResult solve_quadratic(const Vector& a, const Vector& b, const MatrixRef& original_cost, const QuadraticOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  validate_transport_inputs(a, b, original_cost, "solve_quadratic");
  // with both marginals fixed, C_ij - u_i - v_j has the same optimal plan;
  // subtracting row then column minima keeps the dual variables small, so
  // f_i + g_j - C_ij loses no precision when lambda is small
  Matrix cost = original_cost;
  const Vector row_min = cost.rowwise().minCoeff();
  cost.colwise() -= row_min;
  const Eigen::RowVectorXd col_min = cost.colwise().minCoeff();
  cost.rowwise() -= col_min;
  const Eigen::Index n = a.size(), m = b.size();
  const double lambda = options.lambda;
  // start with every entry active: f_i + g_j - C_ij >= 2 lambda a_i > 0
  Vector f(n), g = Vector::Zero(m);
  for (Eigen::Index i = 0; i < n; ++i) f[i] = cost.row(i).maxCoeff() + 2 * lambda * a[i];
  const double scale = 1.0 + std::max(a.maxCoeff(), b.maxCoeff());
  TransportResult result;
  result.status = Status::kNotConverged;
  DualPoint point = evaluate_dual(a, b, cost, lambda, f, g);
  Matrix hessian(n + m, n + m);
  Vector grad(n + m), step(n + m);
  for (long it = 0; it < options.max_iterations; ++it) {
    const double err = std::max(point.grad_f.cwiseAbs().maxCoeff(), point.grad_g.cwiseAbs().maxCoeff());
    if (err <= options.tolerance * scale) {
      result.status = Status::kOptimal;
      break;
    }
    result.iterations = it + 1;
    // generalised Hessian of the (negated) dual: [diag(r) A; A^T diag(c)] / (2 lambda)
    hessian.setZero();
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < m; ++j)
        if (f[i] + g[j] - cost(i, j) > 0) {
          hessian(i, i) += 1;
          hessian(n + j, n + j) += 1;
          hessian(i, n + j) = hessian(n + j, i) = 1;
        }
    hessian /= 2 * lambda;
    // ridge: the Hessian is singular along (1, -1) and for inactive rows
    const double ridge = 1e-12 * std::max(hessian.diagonal().maxCoeff(), 1.0 / (2 * lambda));
    hessian.diagonal().array() += ridge;
    grad << point.grad_f, point.grad_g;
    step = hessian.ldlt().solve(grad);
    // backtracking on the concave dual (Armijo); near the solution the dual's
    // changes fall below its rounding, so a step that shrinks the gradient is
    // accepted too
    double t = 1.0;
    const double slope = grad.dot(step);
    const double grad_norm = grad.norm();
    for (int ls = 0; ls < 60; ++ls) {
      const Vector f_new = f + t * step.head(n);
      const Vector g_new = g + t * step.tail(m);
      DualPoint trial = evaluate_dual(a, b, cost, lambda, f_new, g_new);
      const double trial_norm = std::sqrt(trial.grad_f.squaredNorm() + trial.grad_g.squaredNorm());
      if (trial.value >= point.value + 1e-4 * t * slope || trial_norm <= (1 - 1e-4 * t) * grad_norm || ls == 59) {
        f = f_new;
        g = g_new;
        point = std::move(trial);
        break;
      }
      t *= 0.5;
    }
  }
  result.plan = ((f.replicate(1, m) + g.transpose().replicate(n, 1) - cost).array().max(0.0) / (2 * lambda)).matrix();
  // duals for the original cost
  f += row_min;
  g += col_min.transpose();
  finish_regularized(result, "quadratic", a, b, original_cost, f, g, lambda * result.plan.squaredNorm(), start);
  return result;
}

}  // namespace psd::ot
