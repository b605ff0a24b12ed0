#pragma once
// One-dimensional optimal transport. For a cost h(x_i - y_j) with h convex the
// monotone (sorted, quantile) coupling is optimal, so OT needs only sorting.
#include <vector>

#include "psd/core/types.hpp"

namespace psd::ot {

struct Coupling1dEntry {
  int i;        // index into x
  int j;        // index into y
  double mass;  // > 0
};

// The monotone coupling of (x, a) and (y, b): quantile t of x paired with
// quantile t of y. Weights need not be normalised but must have equal totals.
// O((N + M) log(N + M)).
std::vector<Coupling1dEntry> sorted_coupling(const Vector& x, const Vector& a, const Vector& y, const Vector& b);

// sum over the sorted coupling of mass * [x_i - y_j]_+ : the exact OT value for
// the hinge cost [x - y]_+ (Remark 2.6: zero iff y stochastically dominates x
// in the "larger is better" order).
double sorted_hinge_ot(const Vector& x, const Vector& a, const Vector& y, const Vector& b);

}  // namespace psd::ot
