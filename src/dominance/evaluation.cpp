#include "psd/dominance/evaluation.hpp"

#include <fmt/format.h>

#include "psd/core/error.hpp"
#include "psd/dominance/match.hpp"
#include "psd/dominance/subdominance.hpp"

namespace psd::dominance {

void EvaluateOptions::validate(int num_features) const {
  if (alpha.size() != 0) validate_alpha_beta(alpha, margin, num_features);
  else validate_alpha_beta(Vector::Ones(num_features), margin, num_features);
  if (weights && weights->cols() != num_features)
    throw InvalidArgument(fmt::format("weights have {} columns but there are {} features", weights->cols(), num_features));
  if (!weights && random_weights < 1)
    throw InvalidArgument(fmt::format("random_weights must be >= 1, got {}", random_weights));
  validate_levels(levels);
  pss.validate();
}

EvaluationReport evaluate(const SampleSet& imitator, const SampleSet& demos, const EvaluateOptions& options) {
  require_same_features(imitator, demos);
  const int k = imitator.num_features();
  options.validate(k);
  EvaluationReport r;
  r.n_demos = demos.size();
  r.n_imitator = imitator.size();
  r.features = imitator.names();
  r.sense = options.sense;
  r.levels = options.levels;
  r.pareto = pareto_dominance(imitator, demos, options.sense);

  Matrix thetas;
  if (options.weights) {
    thetas = *options.weights;
  } else {
    Rng rng(options.seed);
    thetas = random_simplex_weights(options.random_weights, k, rng);
  }
  r.stochastic = dominance_rate(imitator, demos, thetas, options.sense, options.jobs);

  r.alpha = options.alpha.size() ? options.alpha : Vector::Ones(k);
  r.margin = options.margin;
  MatchOptions exact;  // eq. (8) on costs priced from the features: O((N + M) K) memory
  exact.alpha = r.alpha;
  exact.margin = r.margin;
  exact.sense = options.sense;
  r.matched_subdominance = match(imitator, demos, exact).value;
  r.pss = pluralistic_subdominance(imitator, demos, options.sense, options.pss);

  if (options.weights) {
    const double s = reward_sign(options.sense);
    for (Eigen::Index t = 0; t < thetas.rows(); ++t) {
      WeightReport w;
      w.theta = thetas.row(t).transpose();
      w.dominance = r.stochastic.per_weight[t];
      w.imitator = risk_profile(s * linear_scores(imitator, w.theta), imitator.weights(), options.levels);
      w.demos = risk_profile(s * linear_scores(demos, w.theta), demos.weights(), options.levels);
      r.per_weight.push_back(std::move(w));
    }
  }
  return r;
}

}  // namespace psd::dominance
