#include "psd/dominance/subdominance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "../ot/network_simplex.hpp"
#include "psd/core/error.hpp"

namespace psd::dominance {

void validate_alpha_beta(const Vector& alpha, double beta, int num_features) {
  if (alpha.size() != num_features)
    throw InvalidArgument(fmt::format("alpha has {} entries but there are {} features", alpha.size(), num_features));
  for (Eigen::Index k = 0; k < alpha.size(); ++k)
    if (!std::isfinite(alpha[k]) || !(alpha[k] > 0))
      throw InvalidArgument(fmt::format("alpha[{}] = {} must be finite and > 0", k, alpha[k]));
  if (!std::isfinite(beta) || beta < 0) throw InvalidArgument(fmt::format("margin beta = {} must be finite and >= 0", beta));
}

double subdominance(const Eigen::Ref<const Vector>& imitator, const Eigen::Ref<const Vector>& demo, const Vector& alpha,
                    double beta, Sense sense) {
  validate_alpha_beta(alpha, beta, static_cast<int>(imitator.size()));
  if (demo.size() != imitator.size()) throw InvalidArgument("subdominance: feature vectors differ in length");
  const double s = reward_sign(sense);  // reward: demo - imitator; cost: imitator - demo
  double total = 0;
  for (Eigen::Index k = 0; k < imitator.size(); ++k)
    total += std::max(alpha[k] * s * (demo[k] - imitator[k]) + beta, 0.0);
  return total;
}

Matrix subdominance_matrix(const SampleSet& imitator, const SampleSet& demos, const Vector& alpha, double beta,
                           Sense sense) {
  require_same_features(imitator, demos);
  validate_alpha_beta(alpha, beta, imitator.num_features());
  const double s = reward_sign(sense);
  const Matrix& x = imitator.features();
  const Matrix& y = demos.features();
  Matrix c(x.rows(), y.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index j = 0; j < y.rows(); ++j) {
      double total = 0;
      for (Eigen::Index k = 0; k < x.cols(); ++k) total += std::max(alpha[k] * s * (y(j, k) - x(i, k)) + beta, 0.0);
      c(i, j) = total;
    }
  return c;
}

MatchedSubdominance matched_subdominance(const SampleSet& imitator, const SampleSet& demos, const Vector& alpha,
                                         double beta, Sense sense, const ot::ExactOptions& options) {
  const Matrix cost = subdominance_matrix(imitator, demos, alpha, beta, sense);
  MatchedSubdominance out;
  out.match = ot::solve_exact(imitator.weights(), demos.weights(), cost, options);
  out.value = out.match.value;
  return out;
}

SparseMatchedSubdominance matched_subdominance_sparse(const SampleSet& imitator, const SampleSet& demos,
                                                      const Vector& alpha, double beta, Sense sense,
                                                      const ot::ExactOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  require_same_features(imitator, demos);
  const int k = imitator.num_features();
  validate_alpha_beta(alpha, beta, k);
  options.validate();
  const double s = reward_sign(sense);

  // rows and columns with positive mass; b rescaled to a's total
  std::vector<int> rows, cols;
  for (int i = 0; i < imitator.size(); ++i)
    if (imitator.weights()[i] > 0) rows.push_back(i);
  for (int j = 0; j < demos.size(); ++j)
    if (demos.weights()[j] > 0) cols.push_back(j);
  const int n = static_cast<int>(rows.size()), m = static_cast<int>(cols.size());
  std::vector<double> x(static_cast<std::size_t>(n) * k), y(static_cast<std::size_t>(k) * m), as(k);
  Vector a(n), b(m);  // Eigen vectors: their sums round as solve_exact's do (same alignment, same order)
  for (int r = 0; r < n; ++r) {
    a[r] = imitator.weights()[rows[r]];
    for (int f = 0; f < k; ++f) x[static_cast<std::size_t>(r) * k + f] = imitator.features()(rows[r], f);
  }
  for (int q = 0; q < m; ++q) {
    b[q] = demos.weights()[cols[q]];
    for (int f = 0; f < k; ++f) y[static_cast<std::size_t>(f) * m + q] = demos.features()(cols[q], f);
  }
  const double total_a = a.sum();
  b *= total_a / b.sum();
  for (int f = 0; f < k; ++f) as[f] = alpha[f] * s;
  const ot::detail::SubdominanceCost cost{x.data(), y.data(), as.data(), k, m, beta};
  // the largest cost scales the simplex's tolerance: exact, as the dense path
  // takes it, so that both make the same pivots (one O(N M K) pass)
  double max_cost = 0;
  {
    std::vector<double> row(static_cast<std::size_t>(m));
    for (int r = 0; r < n; ++r) max_cost = std::max(max_cost, ot::detail::max_abs_cost(cost.row(r, 0, m, row.data()), m));
  }
  ot::detail::TransportSimplex<ot::detail::SubdominanceCost> simplex(cost, a.data(), b.data(), n, m, max_cost);
  const auto stats = simplex.run(options.max_iterations, options.block_size);

  SparseMatchedSubdominance out;
  const double crumb = 1e-14 * total_a;  // flows below this are rounding of the augmentations
  struct Entry {
    int i, j;
    double mass;
  };
  std::vector<Entry> entries;
  entries.reserve(static_cast<std::size_t>(n + m));
  simplex.for_each_basic_arc([&](int i, int j, double flow) {
    if (flow <= crumb) return;
    entries.push_back({i, j, flow});
    out.value += flow * cost(i, j);
  });
  std::sort(entries.begin(), entries.end(), [](const Entry& p, const Entry& q) { return p.i != q.i ? p.i < q.i : p.j < q.j; });
  for (const Entry& e : entries) {
    out.plan.rows.push_back(rows[e.i]);
    out.plan.cols.push_back(cols[e.j]);
    out.plan.mass.push_back(e.mass);
  }
  out.row_dual = Vector::Constant(imitator.size(), std::numeric_limits<double>::quiet_NaN());
  out.col_dual = Vector::Constant(demos.size(), std::numeric_limits<double>::quiet_NaN());
  for (int r = 0; r < n; ++r) out.row_dual[rows[r]] = simplex.row_potential(r);
  for (int q = 0; q < m; ++q) out.col_dual[cols[q]] = simplex.col_potential(q);
  out.status = stats.optimal ? ot::Status::kOptimal : ot::Status::kIterationLimit;
  out.iterations = stats.pivots;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace psd::dominance
