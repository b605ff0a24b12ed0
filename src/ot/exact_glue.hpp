#pragma once
// Internal: what every exact solve does around the network simplex, for any
// cost model: keep the rows and columns of positive mass (b rescaled to a's
// total), solve there, drop the flows that are rounding crumbs, and scatter
// plan and duals back to the original indices. The duals of dropped rows and
// columns are defined one way for every caller: the largest value keeping
// f_i + g_j <= C_ij (rows first, against the kept columns; then columns,
// against every row). Used by solve_exact (dense costs) and by
// dominance::match's exact solver (eq. 7 priced from the features);
// solve_quadratic uses positive_support's rows and columns and
// complete_dropped_duals.
#include <algorithm>
#include <limits>
#include <vector>

#include "network_simplex.hpp"
#include "psd/core/types.hpp"
#include "psd/ot/exact.hpp"

namespace psd::ot::detail {

// The rows of a and columns of b with positive mass, their masses, b's rescaled to a's total.
struct PositiveSupport {
  std::vector<int> rows, cols;
  Vector a, b;
};
inline PositiveSupport positive_support(const Vector& a, const Vector& b) {
  PositiveSupport s;
  for (int i = 0; i < a.size(); ++i)
    if (a[i] > 0) s.rows.push_back(i);
  for (int j = 0; j < b.size(); ++j)
    if (b[j] > 0) s.cols.push_back(j);
  const auto n = static_cast<Eigen::Index>(s.rows.size()), m = static_cast<Eigen::Index>(s.cols.size());
  s.a.resize(n);
  s.b.resize(m);
  for (Eigen::Index r = 0; r < n; ++r) s.a[r] = a[s.rows[static_cast<std::size_t>(r)]];
  for (Eigen::Index q = 0; q < m; ++q) s.b[q] = b[s.cols[static_cast<std::size_t>(q)]];
  s.b *= s.a.sum() / s.b.sum();
  return s;
}

// The duals of the rows and columns of zero mass, by the rule above: the
// largest value keeping f_i + g_j <= C_ij, rows first (against the kept
// columns `cols`), then columns (against every row). row_dual and col_dual
// hold the kept rows' and columns' duals in the original indices; full_cost(i, j)
// is C_ij there. Also used by solve_quadratic, whose dropped entries stay inactive.
template <class FullCost>
void complete_dropped_duals(const Vector& a, const Vector& b, const std::vector<int>& cols, const FullCost& full_cost,
                            Vector& row_dual, Vector& col_dual) {
  for (int i = 0; i < a.size(); ++i) {
    if (a[i] > 0) continue;
    double f = std::numeric_limits<double>::infinity();
    for (int col : cols) f = std::min(f, full_cost(i, col) - col_dual[col]);
    row_dual[i] = f;
  }
  for (int j = 0; j < b.size(); ++j) {
    if (b[j] > 0) continue;
    double g = std::numeric_limits<double>::infinity();
    for (int i = 0; i < a.size(); ++i) g = std::min(g, full_cost(i, j) - row_dual[i]);
    col_dual[j] = g;
  }
}

// An exact solution in the original indices.
struct BasicSolution {
  std::vector<int> rows, cols;  // the basic arcs that carry more than a crumb, in the simplex's order
  std::vector<double> mass;
  double value = 0;             // sum of mass * C over them
  Vector row_dual, col_dual;    // f, g of every row and column (dropped ones by the rule above)
  double marginal_error = 0;    // max |plan marginal - a|, |plan marginal - b|
  SimplexStats stats;
};

// Solves on `support` with the cost model `cost` (indices into support.rows
// and .cols; max_cost bounds its |C_ij|); full_cost(i, j) is C_ij in the
// original indices, called only for the duals of dropped rows and columns.
template <class Cost, class FullCost>
BasicSolution solve_on_support(const PositiveSupport& support, const Vector& a, const Vector& b, const Cost& cost,
                               double max_cost, const ExactOptions& options, const FullCost& full_cost) {
  const int n = static_cast<int>(support.rows.size()), m = static_cast<int>(support.cols.size());
  TransportSimplex<Cost> simplex(cost, support.a.data(), support.b.data(), n, m, max_cost);
  BasicSolution s;
  s.stats = simplex.run(options.max_iterations, options.block_size);
  Vector row_mass = Vector::Zero(a.size()), col_mass = Vector::Zero(b.size());
  const double crumb = 1e-14 * support.a.sum();  // flows below this are rounding of the augmentations
  simplex.for_each_basic_arc([&](int i, int j, double flow) {
    if (flow <= crumb) return;
    const int row = support.rows[static_cast<std::size_t>(i)], col = support.cols[static_cast<std::size_t>(j)];
    s.rows.push_back(row);
    s.cols.push_back(col);
    s.mass.push_back(flow);
    s.value += flow * cost(i, j);
    row_mass[row] += flow;
    col_mass[col] += flow;
  });
  s.row_dual = Vector::Zero(a.size());
  s.col_dual = Vector::Zero(b.size());
  for (int r = 0; r < n; ++r) s.row_dual[support.rows[static_cast<std::size_t>(r)]] = simplex.row_potential(r);
  for (int q = 0; q < m; ++q) s.col_dual[support.cols[static_cast<std::size_t>(q)]] = simplex.col_potential(q);
  complete_dropped_duals(a, b, support.cols, full_cost, s.row_dual, s.col_dual);
  s.marginal_error = std::max((row_mass - a).cwiseAbs().maxCoeff(), (col_mass - b).cwiseAbs().maxCoeff());
  return s;
}

}  // namespace psd::ot::detail
