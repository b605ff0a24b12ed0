#pragma once
// Internal: eq. (7), written once. One term of the subdominance, the cost
// model the network simplex prices from the features, and through it the
// N x M matrix; subdominance(), subdominance_matrix() and
// exact_sparse_match() (dominance::match) all evaluate it here, bit for bit alike.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"

namespace psd::dominance::detail {

// [signed_alpha (demo - imitator) + beta]_+ with signed_alpha = alpha_k * reward_sign(sense):
// feature k's term of subdom(imitator, demo).
inline double subdominance_term(double signed_alpha, double demo, double imitator, double beta) {
  return std::max(signed_alpha * (demo - imitator) + beta, 0.0);
}

// C_ij = sum_k subdominance_term(as_k, y_jk, x_ik, beta): x n x k row-major
// (imitator), y k columns of m (demonstrations, one contiguous array per
// feature, so a row of costs vectorises over j). A cost model of
// ot::detail::TransportSimplex.
struct SubdominanceCost {
  const double* x;
  const double* y;
  const double* as;
  int k, m;
  double beta;
  double operator()(int i, int j) const {
    double total = 0;
    for (int f = 0; f < k; ++f)
      total += subdominance_term(as[f], y[static_cast<std::int64_t>(f) * m + j], x[static_cast<std::int64_t>(i) * k + f], beta);
    return total;
  }
  // writes C_i,j0 .. C_i,j0+len-1 into scratch (vectorised over j) and returns it
  const double* row(int i, int j0, int len, double* scratch) const {
    for (int t = 0; t < len; ++t) scratch[t] = 0;
    for (int f = 0; f < k; ++f) {
      const double xi = x[static_cast<std::int64_t>(i) * k + f], a = as[f];
      const double* yf = y + static_cast<std::int64_t>(f) * m + j0;
#pragma omp simd
      for (int t = 0; t < len; ++t) scratch[t] += subdominance_term(a, yf[t], xi, beta);
    }
    return scratch;
  }
};

// The features of the rows `rows` of imitator and `cols` of demos laid out
// for SubdominanceCost, with as = alpha * reward_sign(sense).
struct SubdominanceLayout {
  int k, m;
  std::vector<double> x, y, as;
  SubdominanceLayout(const SampleSet& imitator, const std::vector<int>& rows, const SampleSet& demos, const std::vector<int>& cols,
                     const Vector& alpha, Sense sense)
      : k(imitator.num_features()),
        m(static_cast<int>(cols.size())),
        x(rows.size() * static_cast<std::size_t>(imitator.num_features())),
        y(static_cast<std::size_t>(imitator.num_features()) * cols.size()),
        as(static_cast<std::size_t>(imitator.num_features())) {
    for (std::size_t r = 0; r < rows.size(); ++r)
      for (int f = 0; f < k; ++f) x[r * static_cast<std::size_t>(k) + static_cast<std::size_t>(f)] = imitator.features()(rows[r], f);
    for (int q = 0; q < m; ++q)
      for (int f = 0; f < k; ++f) y[static_cast<std::size_t>(f) * static_cast<std::size_t>(m) + static_cast<std::size_t>(q)] = demos.features()(cols[static_cast<std::size_t>(q)], f);
    for (int f = 0; f < k; ++f) as[static_cast<std::size_t>(f)] = alpha[f] * reward_sign(sense);
  }
  SubdominanceCost cost(double beta) const { return {x.data(), y.data(), as.data(), k, m, beta}; }
};

}  // namespace psd::dominance::detail
