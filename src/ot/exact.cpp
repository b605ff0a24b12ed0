// solve_exact(): validation, the dense cost model, and the plan as an N x M
// matrix; the rest (zero-weight rows and columns, crumbs, duals) is
// exact_glue.hpp's, shared with the implicit-cost solve.
#include "psd/ot/exact.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "exact_glue.hpp"
#include "psd/core/error.hpp"
#include "psd/core/interrupt.hpp"
#include "psd/core/parallel.hpp"

namespace psd::ot {

void ExactOptions::validate() const {
  if (max_iterations < 1) throw InvalidArgument("ExactOptions.max_iterations must be >= 1, got " + std::to_string(max_iterations));
  if (block_size < 0) throw InvalidArgument("ExactOptions.block_size must be >= 0, got " + std::to_string(block_size));
}

TransportResult solve_exact(const Vector& a, const Vector& b, const MatrixRef& cost, const ExactOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  validate_transport_inputs(a, b, cost, "solve_exact");

  const detail::PositiveSupport support = detail::positive_support(a, b);
  const auto& rows = support.rows;
  const auto& cols = support.cols;
  const int n = static_cast<int>(rows.size()), m = static_cast<int>(cols.size());
  // the simplex reads the cost as one row-major block: copy only when rows or
  // columns are dropped or the view is strided
  const bool compact = n == a.size() && m == b.size() && (m == 0 || cost.outerStride() == m);
  Matrix reduced_cost;
  if (!compact) {
    reduced_cost.resize(n, m);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < m; ++c) reduced_cost(r, c) = cost(rows[static_cast<std::size_t>(r)], cols[static_cast<std::size_t>(c)]);
  }
  const Eigen::Map<const Matrix> c(compact ? cost.data() : reduced_cost.data(), n, m);
  const detail::BasicSolution solution = detail::solve_on_support(
      support, a, b, detail::DenseCost{c.data(), m}, detail::max_abs_cost(c.data(), static_cast<std::int64_t>(n) * m), options,
      [&](int i, int j) { return cost(i, j); });
  const auto& stats = solution.stats;

  TransportResult result;
  result.plan = Matrix::Zero(a.size(), b.size());
  for (std::size_t e = 0; e < solution.mass.size(); ++e) result.plan(solution.rows[e], solution.cols[e]) = solution.mass[e];
  result.value = solution.value;
  result.row_dual = solution.row_dual;
  result.col_dual = solution.col_dual;
  result.objective = result.value;
  result.marginal_error = solution.marginal_error;
  result.iterations = stats.pivots;
  result.status = stats.optimal ? Status::kOptimal : Status::kIterationLimit;
  result.message = stats.optimal ? "network simplex: optimal" : "network simplex: pivot limit reached";
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::vector<TransportResult> solve_exact_batch(const MatrixRef& a, const MatrixRef& b, const MatrixRef& costs,
                                               const ExactOptions& options, int jobs) {
  options.validate();
  const Eigen::Index count = a.rows(), n = a.cols(), m = b.cols();
  if (b.rows() != count)
    throw InvalidArgument("solve_exact_batch: a has " + std::to_string(count) + " problems (rows), b " + std::to_string(b.rows()));
  if (costs.rows() != count * n || costs.cols() != m)
    throw InvalidArgument("solve_exact_batch: " + std::to_string(count) + " problems of " + std::to_string(n) + " x " +
                          std::to_string(m) + " need a (" + std::to_string(count * n) + ") x " + std::to_string(m) +
                          " stack of costs, got " + std::to_string(costs.rows()) + " x " + std::to_string(costs.cols()));
  if (jobs < 0) throw InvalidArgument("solve_exact_batch: jobs must be >= 0, got " + std::to_string(jobs));
  std::vector<TransportResult> results(static_cast<std::size_t>(count));
  // the calling thread is one of the workers (run_in_parallel): its solves
  // ask check_interrupt every 1024 pivots, and it asks between problems
  run_in_parallel(results.size(), jobs, [&](std::size_t p) {
    check_interrupt();
    const auto i = static_cast<Eigen::Index>(p);
    try {
      results[p] = solve_exact(a.row(i).transpose(), b.row(i).transpose(), costs.middleRows(i * n, n), options);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("problem " + std::to_string(p) + ": " + e.what());
    }
  });
  return results;
}

}  // namespace psd::ot
