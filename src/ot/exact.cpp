// Glue between solve_exact() and the network simplex: validation, removal of
// zero-weight rows and columns, and scattering of plan and duals back.
#include "psd/ot/exact.hpp"

#include <chrono>
#include <limits>

#include "network_simplex.hpp"
#include "psd/core/error.hpp"

namespace psd::ot {

void ExactOptions::validate() const {
  if (max_iterations < 1) throw InvalidArgument("ExactOptions.max_iterations must be >= 1, got " + std::to_string(max_iterations));
  if (block_size < 0) throw InvalidArgument("ExactOptions.block_size must be >= 0, got " + std::to_string(block_size));
}

TransportResult solve_exact(const Vector& a, const Vector& b, const MatrixRef& cost, const ExactOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  validate_transport_inputs(a, b, cost, "solve_exact");

  // keep rows and columns with positive mass; rescale b to a's total
  std::vector<int> rows, cols;
  for (int i = 0; i < a.size(); ++i)
    if (a[i] > 0) rows.push_back(i);
  for (int j = 0; j < b.size(); ++j)
    if (b[j] > 0) cols.push_back(j);
  const int n = static_cast<int>(rows.size()), m = static_cast<int>(cols.size());
  // the simplex reads the cost as one row-major block: copy only when rows or
  // columns are dropped or the view is strided
  const bool compact = n == a.size() && m == b.size() && (m == 0 || cost.outerStride() == m);
  Matrix reduced_cost;
  if (!compact) {
    reduced_cost.resize(n, m);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < m; ++c) reduced_cost(r, c) = cost(rows[r], cols[c]);
  }
  const Eigen::Map<const Matrix> c(compact ? cost.data() : reduced_cost.data(), n, m);
  Vector ra(n), rb(m);
  for (int r = 0; r < n; ++r) ra[r] = a[rows[r]];
  for (int q = 0; q < m; ++q) rb[q] = b[cols[q]];
  rb *= ra.sum() / rb.sum();

  detail::TransportSimplex<detail::DenseCost> simplex(detail::DenseCost{c.data(), m}, ra.data(), rb.data(), n, m,
                                                      detail::max_abs_cost(c.data(), static_cast<std::int64_t>(n) * m));
  const auto stats = simplex.run(options.max_iterations, options.block_size);

  TransportResult result;
  result.plan = Matrix::Zero(a.size(), b.size());
  // value and marginals from the n + m - 1 basic arcs (the rest carry zero)
  Vector row_mass = Vector::Zero(a.size()), col_mass = Vector::Zero(b.size());
  // flows below 1e-14 of the total are rounding crumbs of the augmentations
  const double crumb = 1e-14 * ra.sum();
  simplex.for_each_basic_arc([&](int i, int j, double flow) {
    if (flow <= crumb) return;
    result.plan(rows[i], cols[j]) = flow;
    result.value += flow * c(i, j);
    row_mass[rows[i]] += flow;
    col_mass[cols[j]] += flow;
  });
  result.row_dual = Vector::Zero(a.size());
  result.col_dual = Vector::Zero(b.size());
  for (int r = 0; r < n; ++r) result.row_dual[rows[r]] = simplex.row_potential(r);
  for (int q = 0; q < m; ++q) result.col_dual[cols[q]] = simplex.col_potential(q);
  // duals of dropped rows / columns: the largest value keeping f_i + g_j <= C_ij
  for (int i = 0; i < a.size(); ++i) {
    if (a[i] > 0) continue;
    double f = std::numeric_limits<double>::infinity();
    for (int q = 0; q < m; ++q) f = std::min(f, cost(i, cols[q]) - result.col_dual[cols[q]]);
    result.row_dual[i] = f;
  }
  for (int j = 0; j < b.size(); ++j) {
    if (b[j] > 0) continue;
    double g = std::numeric_limits<double>::infinity();
    for (int i = 0; i < a.size(); ++i) g = std::min(g, cost(i, j) - result.row_dual[i]);
    result.col_dual[j] = g;
  }
  result.objective = result.value;
  result.marginal_error = std::max((row_mass - a).cwiseAbs().maxCoeff(), (col_mass - b).cwiseAbs().maxCoeff());
  result.iterations = stats.pivots;
  result.status = stats.optimal ? Status::kOptimal : Status::kIterationLimit;
  result.message = stats.optimal ? "network simplex: optimal" : "network simplex: pivot limit reached";
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace psd::ot
