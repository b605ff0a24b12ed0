#pragma once
// Clp formulations of psd's transport problems, for cross-checks.
#include "psd/solvers/clp_qp.hpp"

namespace psd::test {

// min <gamma, C> + lambda ||gamma||^2 (lambda = 0: the LP of eq. 3),
// both marginals fixed (b may be empty for the one-sided problem).
inline solvers::ClpSolution clp_transport(const Vector& a, const Vector& b, const Matrix& c, double lambda,
                                          bool marginal_regularizer = false) {
  const int n = static_cast<int>(c.rows()), m = static_cast<int>(c.cols());
  const bool two_sided = a.size() > 0;
  solvers::QuadraticProgram p;
  const int extra = marginal_regularizer ? n : 0;  // p_i = sum_j gamma_ij
  p.objective = Vector::Zero(n * m + extra);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) p.objective[i * m + j] = c(i, j);
  if (lambda > 0) {
    p.quadratic_diagonal = Vector::Zero(n * m + extra);
    if (marginal_regularizer) p.quadratic_diagonal.tail(n).setConstant(2 * lambda);
    else p.quadratic_diagonal.head(n * m).setConstant(2 * lambda);
  }
  int row = 0;
  std::vector<double> lo, hi;
  if (two_sided)
    for (int i = 0; i < n; ++i, ++row) {
      for (int j = 0; j < m; ++j) p.a.push_back({row, i * m + j, 1.0});
      lo.push_back(a[i]);
      hi.push_back(a[i]);
    }
  for (int j = 0; j < m; ++j, ++row) {
    for (int i = 0; i < n; ++i) p.a.push_back({row, i * m + j, 1.0});
    lo.push_back(b[j]);
    hi.push_back(b[j]);
  }
  if (marginal_regularizer)
    for (int i = 0; i < n; ++i, ++row) {
      for (int j = 0; j < m; ++j) p.a.push_back({row, i * m + j, 1.0});
      p.a.push_back({row, n * m + i, -1.0});
      lo.push_back(0);
      hi.push_back(0);
    }
  p.num_rows = row;
  p.row_lower = Eigen::Map<Vector>(lo.data(), row);
  p.row_upper = Eigen::Map<Vector>(hi.data(), row);
  return solvers::solve_with_clp(p);
}

}  // namespace psd::test
