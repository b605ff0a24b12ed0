#include "psd/dominance/subdominance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "../ot/exact_glue.hpp"
#include "../ot/network_simplex_impl.hpp"
#include "sparse_match.hpp"
#include "subdominance_cost.hpp"
#include "psd/core/error.hpp"

namespace psd::ot::detail {
// the network simplex on costs priced from the features (the member templates are in network_simplex_impl.hpp)
template class TransportSimplex<dominance::detail::SubdominanceCost>;
}  // namespace psd::ot::detail

namespace psd::dominance {

namespace {
std::vector<int> all_indices(int count) {
  std::vector<int> out(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) out[static_cast<std::size_t>(i)] = i;
  return out;
}
}  // namespace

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
  for (Eigen::Index k = 0; k < imitator.size(); ++k) total += detail::subdominance_term(alpha[k] * s, demo[k], imitator[k], beta);
  return total;
}

Matrix subdominance_matrix(const SampleSet& imitator, const SampleSet& demos, const Vector& alpha, double beta,
                           Sense sense) {
  require_same_features(imitator, demos);
  validate_alpha_beta(alpha, beta, imitator.num_features());
  const detail::SubdominanceLayout layout(imitator, all_indices(imitator.size()), demos, all_indices(demos.size()), alpha, sense);
  const detail::SubdominanceCost cost = layout.cost(beta);
  Matrix c(imitator.size(), demos.size());
  std::vector<double> row(static_cast<std::size_t>(demos.size()));
  for (int i = 0; i < imitator.size(); ++i) {
    const double* r = cost.row(i, 0, demos.size(), row.data());
    for (int j = 0; j < demos.size(); ++j) c(i, j) = r[j];
  }
  return c;
}

}  // namespace psd::dominance

namespace psd::dominance::detail {

SparseMatch exact_sparse_match(const SampleSet& imitator, const SampleSet& demos, const Vector& alpha, double beta, Sense sense,
                               const ot::ExactOptions& options, std::size_t dense_cost_bytes) {
  const auto start = std::chrono::steady_clock::now();
  require_same_features(imitator, demos);
  const int k = imitator.num_features();
  validate_alpha_beta(alpha, beta, k);
  options.validate();

  const ot::detail::PositiveSupport support = ot::detail::positive_support(imitator.weights(), demos.weights());
  const int n = static_cast<int>(support.rows.size()), m = static_cast<int>(support.cols.size());
  const SubdominanceLayout layout(imitator, support.rows, demos, support.cols, alpha, sense);
  const SubdominanceCost cost = layout.cost(beta);
  // the largest cost scales the simplex's tolerance: exact, as the dense path
  // takes it, so that both make the same pivots (one O(N M K) pass)
  double max_cost = 0;
  {
    std::vector<double> row(static_cast<std::size_t>(m));
    for (int r = 0; r < n; ++r) max_cost = std::max(max_cost, ot::detail::max_abs_cost(cost.row(r, 0, m, row.data()), m));
  }
  // the duals of zero-weight rows and columns need their costs: priced from every row and column
  std::optional<SubdominanceLayout> full;
  if (n < imitator.size() || m < demos.size())
    full.emplace(imitator, dominance::all_indices(imitator.size()), demos, dominance::all_indices(demos.size()), alpha, sense);
  const auto off_support = [&](int i, int j) { return full->cost(beta)(i, j); };
  // below the cap the simplex reads a dense copy of the same costs (bit for
  // bit, so the same pivots and plan): pricing then loads one number per arc
  // instead of evaluating K terms
  const bool dense = static_cast<double>(n) * m * sizeof(double) <= static_cast<double>(dense_cost_bytes);
  ot::detail::BasicSolution solution;
  if (dense) {
    Matrix c(n, m);
    for (int r = 0; r < n; ++r) {
      const double* row = cost.row(r, 0, m, c.row(r).data());
      if (row != c.row(r).data()) std::copy(row, row + m, c.row(r).data());
    }
    solution = ot::detail::solve_on_support(support, imitator.weights(), demos.weights(), ot::detail::DenseCost{c.data(), m},
                                            max_cost, options, off_support);
  } else {
    solution = ot::detail::solve_on_support(support, imitator.weights(), demos.weights(), cost, max_cost, options, off_support);
  }
  const auto& stats = solution.stats;

  SparseMatch out;
  out.value = solution.value;
  std::vector<std::size_t> order(solution.mass.size());
  for (std::size_t e = 0; e < order.size(); ++e) order[e] = e;
  std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) {
    return solution.rows[p] != solution.rows[q] ? solution.rows[p] < solution.rows[q] : solution.cols[p] < solution.cols[q];
  });
  for (std::size_t e : order) {
    out.plan.rows.push_back(solution.rows[e]);
    out.plan.cols.push_back(solution.cols[e]);
    out.plan.mass.push_back(solution.mass[e]);
  }
  out.row_dual = solution.row_dual;
  out.col_dual = solution.col_dual;
  out.marginal_error = solution.marginal_error;
  out.status = stats.optimal ? ot::Status::kOptimal : ot::Status::kIterationLimit;
  out.iterations = stats.pivots;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace psd::dominance::detail
