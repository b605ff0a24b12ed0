#pragma once
// First-order stochastic dominance of the linear reward r_theta = theta . f
// (Definition 2.4) for one theta, and its rate over many theta.
#include "psd/core/rng.hpp"
#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"

namespace psd::dominance {

// Two values are tied when |x - y| <= kTieTolerance * (1 + |x|).
inline constexpr double kTieTolerance = 1e-9;
// Cumulative probabilities closer than this count as equal.
inline constexpr double kProbabilityTolerance = 1e-12;

struct StochasticDominance {
  bool weak = false;    // imitator's reward CDF never above the demos' (for costs: CDF of theta.f never below)
  bool strict = false;  // weak, and different at some threshold
};

// Per-trajectory linear scores theta . f (N values; theta used as given).
Vector linear_scores(const SampleSet& set, const Vector& theta);

// Definition 2.4 for one theta >= 0 (K entries, not normalised).
// Cost sense: P_imit(theta.f <= c) >= P_demo(theta.f <= c) for all c.
// Reward sense: P_imit(theta.f >= c) >= P_demo(theta.f >= c) for all c.
// O((N + M) log(N + M)).
StochasticDominance stochastic_dominance(const SampleSet& imitator, const SampleSet& demos, const Vector& theta,
                                         Sense sense);

struct DominanceRate {
  int num_weights = 0;
  double rate = 0;                 // fraction of theta rows with weak dominance
  double strict_rate = 0;          // fraction with strict dominance
  std::vector<StochasticDominance> per_weight;  // one per theta row
};

// Dominance for every row of thetas (T x K). Rows are split over `jobs`
// workers (0: this process's share of the cores, resolve_jobs); the result does not depend on it.
DominanceRate dominance_rate(const SampleSet& imitator, const SampleSet& demos, const Matrix& thetas, Sense sense,
                             int jobs = 0);

// count x k matrix of weights drawn uniformly from the simplex (Dirichlet(1,...,1)).
Matrix random_simplex_weights(int count, int k, Rng& rng);

}  // namespace psd::dominance
