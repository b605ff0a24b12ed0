#include "psd/solvers/clp_qp.hpp"

#include <ClpSimplex.hpp>
#include <CoinPackedMatrix.hpp>

#include "psd/core/error.hpp"

namespace psd::solvers {

ClpSolution solve_with_clp(const QuadraticProgram& p) {
  const int n = static_cast<int>(p.objective.size());
  if (p.row_lower.size() != p.num_rows || p.row_upper.size() != p.num_rows)
    throw InvalidArgument("solve_with_clp: row bounds must have num_rows entries");
  if (p.quadratic_diagonal.size() != 0 && p.quadratic_diagonal.size() != n)
    throw InvalidArgument("solve_with_clp: quadratic_diagonal must be empty or have n entries");
  std::vector<int> rows, cols;
  std::vector<double> values;
  for (const auto& e : p.a) {
    if (e.row < 0 || e.row >= p.num_rows || e.col < 0 || e.col >= n)
      throw InvalidArgument("solve_with_clp: matrix entry out of range");
    rows.push_back(e.row);
    cols.push_back(e.col);
    values.push_back(e.value);
  }
  CoinPackedMatrix matrix(true, rows.data(), cols.data(), values.data(), static_cast<CoinBigIndex>(values.size()));
  matrix.setDimensions(p.num_rows, n);
  auto finite_or_max = [](double v) { return std::isinf(v) ? (v > 0 ? COIN_DBL_MAX : -COIN_DBL_MAX) : v; };
  std::vector<double> col_lo(n, 0.0), col_hi(n, COIN_DBL_MAX), row_lo(p.num_rows), row_hi(p.num_rows);
  for (int j = 0; j < n; ++j) {
    if (p.col_lower.size()) col_lo[j] = finite_or_max(p.col_lower[j]);
    if (p.col_upper.size()) col_hi[j] = finite_or_max(p.col_upper[j]);
  }
  for (int r = 0; r < p.num_rows; ++r) {
    row_lo[r] = finite_or_max(p.row_lower[r]);
    row_hi[r] = finite_or_max(p.row_upper[r]);
  }
  ClpSimplex model;
  model.setLogLevel(0);
  model.loadProblem(matrix, col_lo.data(), col_hi.data(), p.objective.data(), row_lo.data(), row_hi.data());
  if (p.quadratic_diagonal.size()) {
    std::vector<CoinBigIndex> starts(n + 1);
    std::vector<int> index;
    std::vector<double> element;
    for (int j = 0; j < n; ++j) {
      starts[j] = static_cast<CoinBigIndex>(index.size());
      if (p.quadratic_diagonal[j] != 0) {
        index.push_back(j);
        element.push_back(p.quadratic_diagonal[j]);
      }
    }
    starts[n] = static_cast<CoinBigIndex>(index.size());
    model.loadQuadraticObjective(n, starts.data(), index.data(), element.data());
  }
  model.primal();
  ClpSolution s;
  s.optimal = model.isProvenOptimal();
  static const char* kStatus[] = {"optimal", "primal infeasible", "dual infeasible", "stopped", "errors"};
  const int st = model.status();
  s.status = st >= 0 && st <= 4 ? kStatus[st] : "unknown";
  s.objective = model.objectiveValue();
  s.x = Eigen::Map<const Vector>(model.primalColumnSolution(), n);
  s.row_dual = Eigen::Map<const Vector>(model.dualRowSolution(), p.num_rows);
  return s;
}

}  // namespace psd::solvers
