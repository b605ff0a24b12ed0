#include "psd/dominance/subdominance.hpp"

#include <cmath>

#include <fmt/format.h>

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

}  // namespace psd::dominance
