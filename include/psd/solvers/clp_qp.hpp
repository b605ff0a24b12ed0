#pragma once
// A small front end to COIN-OR Clp for linear and diagonal convex quadratic
// programs in the form
//   min c.x + 0.5 sum_i q_i x_i^2   s.t.  row_lower <= A x <= row_upper,  lower <= x <= upper.
// Used to cross-check psd's own solvers and for the LPs of the baselines.
#include <limits>
#include <string>
#include <vector>

#include "psd/core/types.hpp"

namespace psd::solvers {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct MatrixEntry {
  int row, col;
  double value;
};

struct QuadraticProgram {
  int num_rows = 0;
  Vector objective;              // c (n)
  Vector quadratic_diagonal;     // q (n), >= 0; empty for a linear program
  std::vector<MatrixEntry> a;    // sparse constraint matrix entries
  Vector row_lower, row_upper;   // num_rows each (equal for equality rows)
  Vector col_lower, col_upper;   // n each; empty means [0, inf)
};

struct ClpSolution {
  bool optimal = false;
  std::string status;  // Clp's status in words
  double objective = 0;
  Vector x;         // primal solution (n)
  Vector row_dual;  // constraint duals (num_rows)
};

// Solves with Clp's primal simplex (quadratic objectives use Clp's
// quadratic primal method). Throws InvalidArgument on malformed input.
ClpSolution solve_with_clp(const QuadraticProgram& program);

}  // namespace psd::solvers
