#pragma once
// Maximum-entropy IRL (Ziebart 2010) on a deterministic finite-horizon grid
// world: P(xi) proportional to exp(-theta . f(xi)) over the goal-reaching
// trajectories, theta fitted so that the expected features match the
// demonstrations'. Exact: trajectories are grouped by their features with
// path counts (env::enumerate_goal_features), so
// P(f) = count(f) exp(-theta . f) / Z.
#include <vector>

#include "psd/core/sample_set.hpp"
#include "psd/env/grid_world.hpp"

namespace psd::algo {

struct MaxEntIrlOptions {
  double learning_rate = 0.05;  // gradient step on the negative log-likelihood
  long max_iterations = 100000;
  double tolerance = 1e-8;  // stop when ||E_model[f] - E_demos[f]||_inf <= tolerance
  void validate() const;
};

struct MaxEntIrlResult {
  Vector theta;        // cost weights (any sign)
  SampleSet imitator;  // distribution over the feature classes
  double feature_gap = 0;  // final ||E_model[f] - E_demos[f]||_inf
  long iterations = 0;
  bool converged = false;
};

MaxEntIrlResult fit_maxent_irl(const std::vector<env::FeatureClass>& classes, const SampleSet& demos,
                               const MaxEntIrlOptions& options = {});

}  // namespace psd::algo
