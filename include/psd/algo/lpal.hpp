#pragma once
// LPAL (Syed, Bowling & Schapire 2008): the linear program over occupancy
// measures that maximises the worst-case feature improvement over the
// demonstrations, max_x min_k (mu_E,k - mu_k(x)) for cost features, i.e. the
// worst case over conical (sign-known) weights of Definition 2.1.
#include "psd/algo/common/grid_policy.hpp"

namespace psd::algo {

struct LpalResult {
  GridPolicy policy;
  TrajectoryDistribution imitator;  // the policy's exact trajectory distribution
  double margin = 0;                // optimal min_k (mu_E,k - mu_k)
  Vector expected_features;         // mu of the policy
  bool optimal = false;
};

// demos: trajectories of `world` (features white, red) with probabilities.
LpalResult fit_lpal(const env::GridWorld& world, const SampleSet& demos);

}  // namespace psd::algo
