// Quadratically regularised OT by semismooth Newton on its smooth dual
// (the dual of Blondel, Seguy & Rolet 2018, "Smooth and Sparse Optimal
// Transport"; the Newton method of Lorenz, Manns & Meyer 2021): concave,
// piecewise quadratic, with generalised Hessian given by the active set
// {f_i + g_j > C_ij}.
//
// Two things make it fast on Algorithm 1's matchings, where lambda is small
// against the costs and the plan has about N + M non-zeros:
// - the start is the exact transport's duals (one network simplex solve),
//   shifted so that the exact plan's arcs are active: the active set is then nearly the final one, and Newton needs a
//   handful of steps instead of walking in from a dense start;
// - the Newton system is reduced to the smaller side by its Schur
//   complement, O(sum_i r_i^2 + M^3) for r_i active entries in row i, instead
//   of factoring the full (N + M) x (N + M) matrix.
#include "psd/ot/quadratic.hpp"

#include <fmt/format.h>

#include <Eigen/Cholesky>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "exact_glue.hpp"
#include "psd/core/error.hpp"
#include "psd/ot/exact.hpp"
#include "psd/core/interrupt.hpp"

namespace psd::ot {

void QuadraticOptions::validate() const {
  if (!(lambda > 0) || !std::isfinite(lambda)) throw InvalidArgument("QuadraticOptions.lambda must be > 0, got " + std::to_string(lambda));
  if (max_iterations < 1) throw InvalidArgument("QuadraticOptions.max_iterations must be >= 1, got " + std::to_string(max_iterations));
  if (!(tolerance > 0)) throw InvalidArgument("QuadraticOptions.tolerance must be > 0, got " + std::to_string(tolerance));
}

namespace {

// The dual D(f, g) = a.f + b.g - sum_ij [f_i + g_j - C_ij]_+^2 / (4 lambda) at
// one point, with its gradient (the marginal residuals of the plan
// gamma = [f + g - C]_+ / (2 lambda)).
struct DualPoint {
  Vector f, g;
  double value = 0;
  Vector grad_f;  // a - gamma 1
  Vector grad_g;  // b - gamma^T 1
  double marginal_error() const { return std::max(grad_f.cwiseAbs().maxCoeff(), grad_g.cwiseAbs().maxCoeff()); }
};

// O(N M): one pass over the cost, row by row (row-major storage).
DualPoint evaluate_dual(const Vector& a, const Vector& b, const Matrix& cost, double lambda, Vector f, Vector g) {
  DualPoint p{std::move(f), std::move(g), 0, a, b};
  p.value = a.dot(p.f) + b.dot(p.g);
  const Eigen::Index m = cost.cols();
  for (Eigen::Index i = 0; i < cost.rows(); ++i) {
    const double* c = cost.row(i).data();
    double row_mass = 0, row_square = 0;
    for (Eigen::Index j = 0; j < m; ++j) {
      const double s = p.f[i] + p.g[j] - c[j];
      if (s <= 0) continue;
      row_square += s * s;
      row_mass += s;
      p.grad_g[j] -= s / (2 * lambda);
    }
    p.value -= row_square / (4 * lambda);
    p.grad_f[i] -= row_mass / (2 * lambda);
  }
  return p;
}

// The active set {(i, j): f_i + g_j > C_ij} of a dual point, row by row
// (compressed rows: row i's columns are columns[row_start[i] .. row_start[i + 1])).
struct ActiveSet {
  std::vector<int> row_start, columns;
  Vector col_count;
  bool covers_support = true;  // every row and column of positive weight has an active entry
};

// The ascent direction of one semismooth Newton step at p: the solution of
// [D_r A; A^T D_c] (s_f, s_g) = 2 lambda (grad_f, grad_g) (A the 0/1 active
// pattern, D_r and D_c its row and column counts, plus a tiny ridge for the
// constant direction (1, -1)), with f eliminated by the Schur complement. A
// row or column without active entries is decoupled from the others; its
// entry of the gradient is its whole marginal, and its step is the rise that
// activates its cheapest entry with that marginal.
ActiveSet newton_direction(const Vector& a, const Vector& b, const Matrix& cost, double lambda, const DualPoint& p,
                           Vector& s_f, Vector& s_g) {
  const Eigen::Index n = cost.rows(), m = cost.cols();
  ActiveSet act;
  act.row_start.reserve(static_cast<std::size_t>(n) + 1);
  act.row_start.push_back(0);
  act.col_count = Vector::Zero(m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double* c = cost.row(i).data();
    for (Eigen::Index j = 0; j < m; ++j)
      if (p.f[i] + p.g[j] - c[j] > 0) {
        act.columns.push_back(static_cast<int>(j));
        act.col_count[j] += 1;
      }
    act.row_start.push_back(static_cast<int>(act.columns.size()));
  }
  const auto row = [&](Eigen::Index i) {
    return std::pair{act.columns.begin() + act.row_start[static_cast<std::size_t>(i)],
                     act.columns.begin() + act.row_start[static_cast<std::size_t>(i) + 1]};
  };
  const double ridge = 1e-10 * std::max(1.0, static_cast<double>(std::max(n, m)));
  const Vector rhs_f = 2 * lambda * p.grad_f, rhs_g = 2 * lambda * p.grad_g;
  // Schur complement S = D_c - A^T D_r^-1 A on the columns that have active entries
  std::vector<int> coupled, position(static_cast<std::size_t>(m), -1);
  for (Eigen::Index j = 0; j < m; ++j)
    if (act.col_count[j] > 0) {
      position[static_cast<std::size_t>(j)] = static_cast<int>(coupled.size());
      coupled.push_back(static_cast<int>(j));
    }
  const auto k = static_cast<Eigen::Index>(coupled.size());
  Matrix schur = Matrix::Zero(k, k);
  Vector rhs(k);
  for (Eigen::Index x = 0; x < k; ++x) rhs[x] = rhs_g[coupled[static_cast<std::size_t>(x)]];
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto [first, last] = row(i);
    if (first == last) continue;
    const double w = 1.0 / (static_cast<double>(last - first) + ridge);
    for (auto j = first; j != last; ++j) {
      const int x = position[static_cast<std::size_t>(*j)];
      rhs[x] -= w * rhs_f[i];
      for (auto l = first; l != last; ++l) schur(x, position[static_cast<std::size_t>(*l)]) -= w;
    }
  }
  for (Eigen::Index x = 0; x < k; ++x) schur(x, x) += act.col_count[coupled[static_cast<std::size_t>(x)]] + ridge;
  s_g.setZero(m);
  if (k > 0) {
    const Vector sol = schur.ldlt().solve(rhs);
    for (Eigen::Index x = 0; x < k; ++x) s_g[coupled[static_cast<std::size_t>(x)]] = sol[x];
  }
  // inactive columns: rise until the cheapest entry carries the column's marginal
  for (Eigen::Index j = 0; j < m; ++j) {
    if (act.col_count[j] > 0 || !(b[j] > 0)) continue;
    act.covers_support = false;
    double gap = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < n; ++i) gap = std::min(gap, cost(i, j) - p.f[i] - p.g[j]);
    s_g[j] = gap + 2 * lambda * b[j];
  }
  s_f.setZero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto [first, last] = row(i);
    if (first != last) {
      double coupling = 0;
      for (auto j = first; j != last; ++j) coupling += s_g[*j];
      s_f[i] = (rhs_f[i] - coupling) / (static_cast<double>(last - first) + ridge);
    } else if (a[i] > 0) {
      act.covers_support = false;
      const double* c = cost.row(i).data();
      double gap = std::numeric_limits<double>::infinity();
      for (Eigen::Index j = 0; j < m; ++j) gap = std::min(gap, c[j] - p.f[i] - p.g[j] - s_g[j]);
      s_f[i] = gap + 2 * lambda * a[i];
    }
  }
  return act;
}

// The full Newton step taken on the plan instead of the duals: gamma_ij +=
// (s_f_i + s_g_j) / (2 lambda) on the active set. In exact arithmetic this is
// the plan of the stepped duals; in floating point it keeps the plan's own
// precision (entries of about 1/N), where recomputing [f + g - C]_+ / (2 lambda)
// from duals of the costs' magnitude loses ulp(C) / (2 lambda) per entry. This
// floor (about 1e-9 for Point Bot's costs at 240 rollouts) is what stops the
// dual iteration short of the tolerance. Entries outside the active set get
// the stepped duals' plan. Returns false when an active entry falls below
// -slack (the active set is then not yet the optimal one); entries in
// [-slack, 0) are set to zero.
bool polished_plan(const Matrix& cost, double lambda, const DualPoint& p, const ActiveSet& act, const Vector& s_f,
                   const Vector& s_g, double slack, Matrix& plan) {
  const Eigen::Index n = cost.rows(), m = cost.cols();
  plan.resize(n, m);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double* c = cost.row(i).data();
    const double f = p.f[i] + s_f[i];
    for (Eigen::Index j = 0; j < m; ++j) plan(i, j) = std::max(f + p.g[j] + s_g[j] - c[j], 0.0) / (2 * lambda);
    for (int e = act.row_start[static_cast<std::size_t>(i)]; e < act.row_start[static_cast<std::size_t>(i) + 1]; ++e) {
      const int j = act.columns[static_cast<std::size_t>(e)];
      const double entry = (p.f[i] + p.g[j] - c[j] + s_f[i] + s_g[j]) / (2 * lambda);
      if (entry < -slack) return false;
      plan(i, j) = std::max(entry, 0.0);
    }
  }
  return true;
}

// A solve on the positive support (rows >= columns), before the duals are
// shifted back to the original cost.
struct ReducedSolution {
  Matrix plan;
  Vector f, g;
  Status status = Status::kNotConverged;
  long iterations = 0;
  bool stalled = false;  // no step improved: the marginal error is at the duals' rounding
};

ReducedSolution solve_on_reduced_cost(const Vector& a, const Vector& b, const Matrix& cost, const QuadraticOptions& options) {
  const Eigen::Index n = a.size(), m = b.size();
  const double lambda = options.lambda;
  // Two starts; Newton begins at the one with the larger dual value:
  // - every entry active: f_i + g_j - C_ij >= 2 lambda a_i > 0 (good when
  //   lambda is large against the costs and the plan is dense);
  // - the exact transport's duals, raised by lambda a_i and lambda b_j so
  //   that the arcs with zero reduced cost, the exact plan's among them, are
  //   active (good when lambda is small and the plan sparse).
  Vector f_dense(n);
  for (Eigen::Index i = 0; i < n; ++i) f_dense[i] = cost.row(i).maxCoeff() + 2 * lambda * a[i];
  DualPoint point = evaluate_dual(a, b, cost, lambda, std::move(f_dense), Vector::Zero(m));
  {
    const TransportResult exact = solve_exact(a, b, cost);
    if (exact.status == Status::kOptimal) {
      DualPoint sparse = evaluate_dual(a, b, cost, lambda, exact.row_dual + lambda * a, exact.col_dual + lambda * b);
      if (sparse.value > point.value) point = std::move(sparse);
    }
  }
  ReducedSolution result;
  const double scale = 1.0 + std::max(a.maxCoeff(), b.maxCoeff());
  Vector s_f(n), s_g(m);
  Matrix polished;
  // Each step first tries the Newton step on the plan (polished_plan): when
  // its entries stay >= 0 and its marginals hold, that plan, usually exact to
  // rounding, is the result. Otherwise the duals take the damped step.
  for (long it = 0; it < options.max_iterations; ++it) {
    check_interrupt();
    const double error = point.marginal_error();
    const ActiveSet act = newton_direction(a, b, cost, lambda, point, s_f, s_g);
    if (act.covers_support && polished_plan(cost, lambda, point, act, s_f, s_g, 1e-3 * options.tolerance * scale, polished)) {
      const double polished_error = marginal_error(polished, a, b);
      if (polished_error <= options.tolerance * scale && polished_error <= error) {
        result.status = Status::kOptimal;
        result.iterations = it + 1;
        result.plan = std::move(polished);
        result.f = point.f + s_f;
        result.g = point.g + s_g;
        return result;
      }
    }
    if (error <= options.tolerance * scale) {
      result.status = Status::kOptimal;
      break;
    }
    result.iterations = it + 1;
    // backtracking on the concave dual (Armijo); near the solution the dual's
    // changes fall below its rounding, so a step that shrinks the gradient is
    // accepted too
    const double slope = point.grad_f.dot(s_f) + point.grad_g.dot(s_g);
    const double grad_norm = std::sqrt(point.grad_f.squaredNorm() + point.grad_g.squaredNorm());
    double t = 1.0;
    bool moved = false;
    for (int ls = 0; ls < 60 && !moved; ++ls, t *= 0.5) {
      DualPoint trial = evaluate_dual(a, b, cost, lambda, point.f + t * s_f, point.g + t * s_g);
      const double trial_norm = std::sqrt(trial.grad_f.squaredNorm() + trial.grad_g.squaredNorm());
      if (trial.value >= point.value + 1e-4 * t * slope || trial_norm <= (1 - 1e-4 * t) * grad_norm) {
        point = std::move(trial);
        moved = true;
      }
    }
    // no step of 2^-59 or longer improves: the marginal error is at the
    // rounding of f_i + g_j - C_ij divided by 2 lambda
    if (!moved) {
      result.stalled = true;
      break;
    }
  }
  result.plan.resize(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) result.plan(i, j) = std::max(point.f[i] + point.g[j] - cost(i, j), 0.0) / (2 * lambda);
  result.f = std::move(point.f);
  result.g = std::move(point.g);
  return result;
}

}  // namespace

TransportResult solve_quadratic(const Vector& a, const Vector& b, const MatrixRef& original_cost, const QuadraticOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  validate_transport_inputs(a, b, original_cost, "solve_quadratic");
  // rows and columns of zero weight carry no mass: solve on the others (with
  // b as given: the totals are equal to 1e-9, and no rescaling is needed here)
  const detail::PositiveSupport support = detail::positive_support(a, b);
  const std::vector<int>& rows = support.rows;
  const std::vector<int>& cols = support.cols;
  const auto n = static_cast<Eigen::Index>(rows.size()), m = static_cast<Eigen::Index>(cols.size());
  Matrix cost(n, m);
  const Vector& a_pos = support.a;
  Vector b_pos(m);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index c = 0; c < m; ++c) cost(r, c) = original_cost(rows[static_cast<std::size_t>(r)], cols[static_cast<std::size_t>(c)]);
  for (Eigen::Index c = 0; c < m; ++c) b_pos[c] = b[cols[static_cast<std::size_t>(c)]];
  // with both marginals fixed, C_ij - u_i - v_j has the same optimal plan;
  // subtracting row then column minima keeps the dual variables small, so
  // f_i + g_j - C_ij loses no precision when lambda is small
  const Vector row_min = cost.rowwise().minCoeff();
  cost.colwise() -= row_min;
  const Eigen::RowVectorXd col_min = cost.colwise().minCoeff();
  cost.rowwise() -= col_min;
  // the Newton system is reduced to the smaller side: solve with rows >= columns
  ReducedSolution solved;
  if (n < m) {
    const Matrix cost_t = cost.transpose();
    solved = solve_on_reduced_cost(b_pos, a_pos, cost_t, options);
    solved.plan.transposeInPlace();
    std::swap(solved.f, solved.g);
  } else {
    solved = solve_on_reduced_cost(a_pos, b_pos, cost, options);
  }
  TransportResult result;
  result.status = solved.status;
  result.iterations = solved.iterations;
  result.plan = Matrix::Zero(a.size(), b.size());
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index c = 0; c < m; ++c) result.plan(rows[static_cast<std::size_t>(r)], cols[static_cast<std::size_t>(c)]) = solved.plan(r, c);
  // duals for the original cost; a dropped row or column gets the largest
  // dual that keeps all its entries inactive
  Vector f = Vector::Zero(a.size()), g = Vector::Zero(b.size());
  for (Eigen::Index r = 0; r < n; ++r) f[rows[static_cast<std::size_t>(r)]] = solved.f[r] + row_min[r];
  for (Eigen::Index c = 0; c < m; ++c) g[cols[static_cast<std::size_t>(c)]] = solved.g[c] + col_min[c];
  detail::complete_dropped_duals(a, b, cols, [&](int i, int j) { return original_cost(i, j); }, f, g);
  const double regularization = options.lambda * result.plan.squaredNorm();
  finish_regularized(result, "quadratic", a, b, original_cost, std::move(f), std::move(g), regularization, start);
  if (solved.stalled)
    result.message = fmt::format("quadratic: stalled at marginal error {:.3g}, the rounding limit of lambda = {} against costs up to {:.3g}",
                                 result.marginal_error, options.lambda, original_cost.cwiseAbs().maxCoeff());
  return result;
}

}  // namespace psd::ot
