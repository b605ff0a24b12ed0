// Newton's method on the entropic dual: the last digits that Sinkhorn's
// linear rate, exp(-range / eps)-slow at small eps, would take thousands of
// sweeps for.
//
// With P_ij = exp((f_i + g_j - C_ij) / eps), r = P 1 and c = P^T 1, the dual
// gradient is (a - r, b - c) and the Hessian -(1/eps) [diag r, P; P^T, diag c].
// The Newton system is solved on g alone (the Schur complement
// S = diag c - P^T diag(1/r) P, a graph Laplacian whose null vector 1 is the
// dual's invariance f + t, g - t; one column is pinned to remove it), then
// df = (eps (a - r) - P dg) / r.
#include "sinkhorn_newton.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <vector>

namespace psd::ot::detail {

namespace {

constexpr double kArmijo = 1e-4;  // sufficient increase, as a fraction of the directional derivative
constexpr int kMaxHalvings = 40;
constexpr int kWarmSweeps = 3;    // Sinkhorn sweeps on the plan before the first Newton step
constexpr double kMaxMove = 4;     // longest first trial step of a dual, in units of eps
constexpr double kSteep = 0.25;    // a step is doubled while D's slope along it stays above this share
constexpr int kStallSteps = 20;    // steps without a 10 % fall of the error end the ascent (back to sweeps)
// Levenberg-Marquardt ridge on the Schur complement's diagonal, relative to
// the column's mass: near-permutation plans couple their clusters by tiny
// entries, which leaves S near-singular in each cluster's shift
constexpr double kRidge = 1e-10;
constexpr double kDenseFill = 0.1;    // no Newton step when the Hessian's plan is denser than this
constexpr double kDenseSchur = 0.05;  // a Schur complement denser than this is factorised as a dense matrix

struct DualPoint {
  Matrix plan;
  Vector rows, cols;     // the plan's marginals
  double objective = 0;  // D(f, g)
  double error = 0;      // max |a - rows|, |b - cols| over rows and columns of positive mass
};

void evaluate(const Vector& a, const Vector& b, const MatrixRef& cost, double eps, const Vector& f, const Vector& g,
              DualPoint& p) {
  const Eigen::Index n = a.size(), m = b.size();
  const double inv = 1 / eps;
  p.plan.resize(n, m);
  double linear = 0;
  // Eigen's vectorised exp clamps its argument at about -709, so the -inf
  // duals of zero-mass rows and columns would give 1e-308, not 0: masked
  // (a multiplication by 0/1: select() runs five times slower here)
  const Eigen::ArrayXd col_on = (b.array() > 0).cast<double>();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(a[i] > 0)) {
      p.plan.row(i).setZero();
      continue;
    }
    p.plan.row(i) = (((g.array() + f[i] - cost.row(i).transpose().array()) * inv).exp() * col_on).transpose();
    linear += a[i] * f[i];
  }
  for (Eigen::Index j = 0; j < m; ++j)
    if (b[j] > 0) linear += b[j] * g[j];
  p.rows = p.plan.rowwise().sum();
  p.cols = Vector::Zero(m);  // row by row: contiguous
  for (Eigen::Index i = 0; i < n; ++i) p.cols += p.plan.row(i).transpose();
  p.objective = linear - eps * p.rows.sum();
  p.error = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (a[i] > 0) p.error = std::max(p.error, std::abs(a[i] - p.rows[i]));
  for (Eigen::Index j = 0; j < m; ++j)
    if (b[j] > 0) p.error = std::max(p.error, std::abs(b[j] - p.cols[j]));
  if (!std::isfinite(p.objective)) p.error = INFINITY;
}

// One Sinkhorn sweep (rows exact, then columns exact) on p's plan, in
// place, scaling the stored plan rather than re-exponentiating it. From a
// start at a new (smaller) epsilon the marginals are far off, and these
// sweeps fix what Newton's global phase would take many steps for.
void sinkhorn_sweep(const Vector& a, const Vector& b, double eps, Vector& f, Vector& g, DualPoint& p) {
  const Eigen::Index n = a.size(), m = b.size();
  Vector row_scale = Vector::Zero(n), col_scale = Vector::Zero(m);
  for (Eigen::Index i = 0; i < n; ++i)
    if (a[i] > 0 && p.rows[i] > 0) {
      row_scale[i] = a[i] / p.rows[i];
      f[i] += eps * std::log(row_scale[i]);
    }
  p.cols.setZero();
  for (Eigen::Index i = 0; i < n; ++i) {
    p.plan.row(i) *= row_scale[i];
    p.cols += p.plan.row(i).transpose();
  }
  for (Eigen::Index j = 0; j < m; ++j)
    if (b[j] > 0 && p.cols[j] > 0) {
      col_scale[j] = b[j] / p.cols[j];
      g[j] += eps * std::log(col_scale[j]);
    }
  for (Eigen::Index i = 0; i < n; ++i) {
    p.plan.row(i).array() *= col_scale.transpose().array();
    p.rows[i] = p.plan.row(i).sum();
  }
}

using SparseRows = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using SparseCols = Eigen::SparseMatrix<double>;

// Turns q = P^T diag(1/r) P into S = diag(c) - q without cancellation: S's
// off-diagonal entries are -q_jk and, S being a graph Laplacian, each
// diagonal entry is the sum of its column's q_jk, k != j (c_j - q_jj loses
// every digit when one row dominates column j). The pinned column's row and
// column become the identity's, and each diagonal entry gets kRidge * c_j.
void laplacian_in_place(SparseCols& q, const Vector& cols, const Vector& b, Eigen::Index pinned) {
  const Eigen::Index m = b.size();
  Vector diagonal = Vector::Zero(m);
  for (Eigen::Index j = 0; j < q.outerSize(); ++j)
    for (SparseCols::InnerIterator it(q, j); it; ++it)
      if (it.row() != it.col()) diagonal[j] += it.value();
  // (the diagonal stays in the pattern: an insertion into a compressed matrix costs O(nnz))
  q.prune([&](Eigen::Index i, Eigen::Index j, double) { return i == j || (i != pinned && j != pinned); });
  q *= -1;
  for (Eigen::Index j = 0; j < q.outerSize(); ++j)
    for (SparseCols::InnerIterator it(q, j); it; ++it)
      if (it.row() == j) it.valueRef() = j == pinned ? 1.0 : diagonal[j] + kRidge * cols[j];
  for (Eigen::Index j = 0; j < m; ++j)  // columns without entries (zero mass)
    if (q.col(j).nonZeros() == 0) q.coeffRef(j, j) = 1.0;
}

// Entries of the Hessian's plan: those at or above `drop` of their row's
// mass; -1 when a row of positive mass has none (its kernel underflowed).
long hessian_entries(const Vector& a, double drop, const DualPoint& p) {
  long kept = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (!(a[i] > 0)) continue;
    if (!(p.rows[i] > 0)) return -1;
    kept += (p.plan.row(i).array() >= drop * p.rows[i]).count();
  }
  return kept;
}

// Whether a Newton step is worth taking at p: false when a row's kernel
// underflowed or the plan is too dense for a sparse factorisation (Sinkhorn's
// sweeps are cheap there, its kernel being well conditioned).
bool newton_applies(const Vector& a, const Vector& b, long kept) {
  return kept >= 0 && static_cast<double>(kept) <= kDenseFill * static_cast<double>(a.size()) * static_cast<double>(b.size());
}

// The Newton direction at p, or false when none is worth taking
// (newton_applies) or the factorisation failed.
bool newton_direction(const Vector& a, const Vector& b, double eps, double drop, const DualPoint& p, Vector& df,
                      Vector& dg) {
  const Eigen::Index n = a.size(), m = b.size();
  const long kept_entries = hessian_entries(a, drop, p);
  if (!newton_applies(a, b, kept_entries)) return false;
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(kept_entries));
  Vector inv_rows = Vector::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(a[i] > 0)) continue;
    const double keep = drop * p.rows[i];
    double kept = 0;
    for (Eigen::Index j = 0; j < m; ++j)
      if (p.plan(i, j) >= keep) {
        entries.emplace_back(i, j, p.plan(i, j));
        kept += p.plan(i, j);
      }
    inv_rows[i] = 1 / kept;
  }
  SparseRows plan(n, m);
  plan.setFromTriplets(entries.begin(), entries.end());
  const Vector kept_cols = plan.transpose() * Vector::Ones(n);
  Eigen::Index pinned = 0;  // the column of largest mass
  for (Eigen::Index j = 0; j < m; ++j)
    if (b[j] > b[pinned]) pinned = j;

  SparseCols schur = SparseCols(plan.transpose()) * SparseRows(inv_rows.asDiagonal() * plan);
  laplacian_in_place(schur, kept_cols, b, pinned);
  const Vector grad_f = (a - p.rows).cwiseProduct((a.array() > 0).cast<double>().matrix());
  const Vector grad_g = (b - p.cols).cwiseProduct((b.array() > 0).cast<double>().matrix());
  Vector rhs = eps * grad_g - plan.transpose() * (eps * grad_f).cwiseProduct(inv_rows);
  for (Eigen::Index j = 0; j < m; ++j)
    if (j == pinned || !(b[j] > 0)) rhs[j] = 0;
  if (static_cast<double>(schur.nonZeros()) > kDenseSchur * static_cast<double>(m) * static_cast<double>(m)) {
    // much fill-in: a blocked dense Cholesky is several times faster than the simplicial one
    const Eigen::LLT<Matrix> llt{Matrix(schur)};
    if (llt.info() != Eigen::Success) return false;
    dg = llt.solve(rhs);
  } else {
    const Eigen::SimplicialLDLT<SparseCols> ldlt(schur);
    if (ldlt.info() != Eigen::Success) return false;
    dg = ldlt.solve(rhs);
    if (ldlt.info() != Eigen::Success) return false;
  }
  df = (eps * grad_f - plan * dg).cwiseProduct(inv_rows);
  return dg.allFinite() && df.allFinite();
}

}  // namespace

double newton_dual_ascent(const Vector& a, const Vector& b, const MatrixRef& cost, double eps, double tolerance,
                          long budget, long& iterations, Vector& f, Vector& g) {
  // the Hessian's plan keeps entries above `drop` of their row's mass: a
  // looser tolerance (an intermediate epsilon) affords a sparser Hessian
  const double drop = std::clamp(tolerance * 1e-2, 1e-12, 1e-6);
  const long budget_end = iterations + budget;
  DualPoint here, trial, candidate;
  evaluate(a, b, cost, eps, f, g, here);
  if (here.error > tolerance && !newton_applies(a, b, hessian_entries(a, drop, here))) return here.error;
  if (here.error > tolerance) {
    for (int sweep = 0; sweep < kWarmSweeps && iterations < budget_end; ++sweep, ++iterations)
      sinkhorn_sweep(a, b, eps, f, g, here);
    evaluate(a, b, cost, eps, f, g, here);  // exact again (the scaled plan has lost its tiny entries)
  }
  Vector df, dg;
  double best_error = here.error;
  int unimproved = 0;  // steps since the error last fell below 0.9 of its best
  while (iterations < budget_end && here.error > tolerance && unimproved < kStallSteps) {
    if (!newton_direction(a, b, eps, drop, here, df, dg)) break;
    // directional derivative of D along (df, dg) at a point
    auto slope_at = [&](const DualPoint& q) {
      double d = 0;
      for (Eigen::Index i = 0; i < a.size(); ++i)
        if (a[i] > 0) d += (a[i] - q.rows[i]) * df[i];
      for (Eigen::Index j = 0; j < b.size(); ++j)
        if (b[j] > 0) d += (b[j] - q.cols[j]) * dg[j];
      return d;
    };
    const double slope = slope_at(here);
    if (!(slope > 0)) break;
    // rounding of D's terms: near the optimum the increase is below it
    const double noise = 64 * DBL_EPSILON * (std::abs(here.objective) + eps * here.rows.sum() + 1);
    auto sufficient = [&](const DualPoint& q, double t) {
      return q.objective >= here.objective + kArmijo * t * slope - noise && q.error < INFINITY;
    };
    // the quadratic model of exp((f + g - C) / eps) holds for moves of a few
    // eps: the first trial moves no dual further, then Armijo backtracking,
    // then doubling while D still rises steeply (a long move along a weakly
    // coupled cluster's shift, where the model is poor but D is concave)
    double t = std::min(1.0, kMaxMove * eps / std::max(df.cwiseAbs().maxCoeff(), dg.cwiseAbs().maxCoeff()));
    bool accepted = false;
    for (int halving = 0; halving < kMaxHalvings && !accepted; ++halving) {
      evaluate(a, b, cost, eps, f + t * df, g + t * dg, trial);  // -inf duals stay -inf (their steps are 0)
      accepted = sufficient(trial, t);
      if (!accepted) t *= 0.5;
    }
    while (accepted && t < 1 && slope_at(trial) > kSteep * slope) {
      const double longer = std::min(1.0, 2 * t);
      evaluate(a, b, cost, eps, f + longer * df, g + longer * dg, candidate);
      if (!sufficient(candidate, longer) || !(candidate.objective > trial.objective)) break;
      std::swap(trial, candidate);
      t = longer;
    }
    if (accepted) {
      f += t * df;
      g += t * dg;
    }
    ++iterations;
    if (!accepted) break;  // a stall: no step increases D
    std::swap(here, trial);
    if (here.error < 0.9 * best_error) {
      best_error = here.error;
      unimproved = 0;
    } else {
      ++unimproved;
    }
  }
  return here.error;
}

}  // namespace psd::ot::detail
