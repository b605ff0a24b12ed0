// One-sided regularised transport, eq. (9) of the paper.
#include "psd/ot/one_sided.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <vector>

#include "psd/core/error.hpp"
#include "psd/core/simplex.hpp"

namespace psd::ot {

std::string to_string(OneSidedRegularizer r) {
  return r == OneSidedRegularizer::kImitatorMarginal ? "marginal" : "plan";
}

OneSidedRegularizer parse_one_sided_regularizer(std::string_view text) {
  if (text == "marginal") return OneSidedRegularizer::kImitatorMarginal;
  if (text == "plan") return OneSidedRegularizer::kPlan;
  throw InvalidArgument("regularizer must be 'marginal' or 'plan', got '" + std::string(text) + "'");
}

void OneSidedOptions::validate() const {
  if (!(lambda > 0) || !std::isfinite(lambda)) throw InvalidArgument("OneSidedOptions.lambda must be > 0, got " + std::to_string(lambda));
  if (max_iterations < 1) throw InvalidArgument("OneSidedOptions.max_iterations must be >= 1, got " + std::to_string(max_iterations));
  if (!(tolerance > 0)) throw InvalidArgument("OneSidedOptions.tolerance must be > 0, got " + std::to_string(tolerance));
}

namespace {

// Projects every column j of y onto the simplex of mass b_j.
void project_columns(const Matrix& y, const Vector& b, Matrix& out, std::vector<double>& scratch) {
  const int n = static_cast<int>(y.rows());
  std::vector<double> column(n), projected(n);
  for (Eigen::Index j = 0; j < y.cols(); ++j) {
    for (int i = 0; i < n; ++i) column[i] = y(i, j);
    project_to_simplex(column.data(), n, b[j], projected.data(), scratch);
    for (int i = 0; i < n; ++i) out(i, j) = projected[i];
  }
}

double marginal_objective(const Matrix& gamma, const Matrix& cost, double lambda) {
  return (gamma.array() * cost.array()).sum() + lambda * gamma.rowwise().sum().squaredNorm();
}

// Frank-Wolfe gap: sum_j (<gamma_.j, G_.j> - b_j min_i G_ij) >= objective - optimum.
double frank_wolfe_gap(const Matrix& gamma, const Matrix& gradient, const Vector& b) {
  double gap = 0;
  for (Eigen::Index j = 0; j < gamma.cols(); ++j)
    gap += gamma.col(j).dot(gradient.col(j)) - b[j] * gradient.col(j).minCoeff();
  return std::max(gap, 0.0);
}

}  // namespace

double fista_momentum(double& t, bool restart) {
  if (restart) {
    t = 1;
    return 0;
  }
  const double t_next = (1 + std::sqrt(1 + 4 * t * t)) / 2;
  const double c = (t - 1) / t_next;
  t = t_next;
  return c;
}

OneSidedResult solve_one_sided(const Vector& b, const Matrix& cost, const OneSidedOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  if (b.size() != cost.cols() || cost.rows() < 1)
    throw InvalidArgument("solve_one_sided: cost is " + std::to_string(cost.rows()) + "x" + std::to_string(cost.cols()) +
                          " but b has " + std::to_string(b.size()) + " entries");
  validate_transport_inputs(Vector::Constant(cost.rows(), b.sum() / static_cast<double>(cost.rows())), b, cost, "solve_one_sided");
  const Eigen::Index n = cost.rows(), m = cost.cols();
  const double lambda = options.lambda;
  std::vector<double> scratch;
  OneSidedResult out;
  TransportResult& result = out.transport;
  result.plan = Matrix::Zero(n, m);

  if (options.regularizer == OneSidedRegularizer::kPlan) {
    // separable: column j minimises C_.j . x + lambda ||x||^2 on the b_j-simplex,
    // i.e. the projection of -C_.j / (2 lambda)
    project_columns((-cost / (2 * lambda)).eval(), b, result.plan, scratch);
    result.objective = (result.plan.array() * cost.array()).sum() + lambda * result.plan.squaredNorm();
    result.status = Status::kOptimal;
    result.message = "one-sided (plan): exact column projections";
  } else {
    // FISTA with adaptive restart; gradient Lipschitz constant 2 lambda m
    const double step = 1.0 / (2 * lambda * static_cast<double>(m));
    Matrix x = Matrix::Zero(n, m), y(n, m), x_prev(n, m), gradient(n, m);
    for (Eigen::Index j = 0; j < m; ++j) x.col(j).setConstant(b[j] / static_cast<double>(n));
    y = x;
    double t = 1, objective = marginal_objective(x, cost, lambda);
    result.status = Status::kNotConverged;
    for (long it = 1; it <= options.max_iterations; ++it) {
      gradient = cost + 2 * lambda * y.rowwise().sum().replicate(1, m);
      x_prev = x;
      project_columns((y - step * gradient).eval(), b, x, scratch);
      const double new_objective = marginal_objective(x, cost, lambda);
      // adaptive restart (O'Donoghue & Candes 2015): when the objective rises,
      // drop the momentum, t = 1 and the next extrapolation point is x itself
      y = x + fista_momentum(t, new_objective > objective) * (x - x_prev);
      objective = new_objective;
      result.iterations = it;
      if (it % 10 == 0 || it == options.max_iterations) {
        gradient = cost + 2 * lambda * x.rowwise().sum().replicate(1, m);
        out.optimality_gap = frank_wolfe_gap(x, gradient, b);
        if (out.optimality_gap <= options.tolerance * (1 + std::abs(objective))) {
          result.status = Status::kOptimal;
          break;
        }
      }
    }
    result.plan = x;
    result.objective = marginal_objective(x, cost, lambda);
    result.message = result.status == Status::kOptimal ? "one-sided (marginal): certified gap within tolerance"
                                                       : "one-sided (marginal): iteration limit before the gap closed";
  }
  result.value = (result.plan.array() * cost.array()).sum();
  out.imitator = result.plan.rowwise().sum();
  result.marginal_error = (result.plan.colwise().sum().transpose() - b).cwiseAbs().maxCoeff();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace psd::ot
