#pragma once
// Bayesian IRL (Ramachandran & Amir 2007) on a grid world: Metropolis-Hastings
// samples of cost weights theta on the simplex given demonstrated actions
// under a Boltzmann likelihood of the optimal finite-horizon Q-values.
#include <cstdint>
#include <string>
#include <vector>

#include "psd/core/types.hpp"
#include "psd/env/grid_world.hpp"

namespace psd::algo {

struct BayesianIrlOptions {
  double beta = 5.0;          // Boltzmann inverse temperature of the action likelihood
  int num_steps = 2000;       // Metropolis-Hastings steps
  int burn_in = 500;          // steps discarded first
  int thin = 5;               // keep every thin-th step after burn-in
  double proposal_std = 0.2;  // random-walk step on the simplex coordinate u (theta = (u, 1 - u))
  // value of a trajectory still outside the goal at the horizon, so that
  // failing is worse than any goal-reaching path (whose cost is <= horizon)
  double unreached_cost = 11.0;
  std::uint64_t seed = 0;
  void validate() const;
};

// Optimal Q(t, s, a) for the cost weights theta (2 entries): the reward of a
// step is -theta . phi(next cell); index (t * cells + s) * 4 + a.
std::vector<double> optimal_q(const env::GridWorld& world, const Vector& theta, double unreached_cost);

// Log-likelihood of the demonstrated action sequences under softmax(beta Q).
double demo_log_likelihood(const env::GridWorld& world, const std::vector<std::string>& demo_actions,
                           const Vector& theta, const BayesianIrlOptions& options);

// Posterior samples (rows: theta on the 2-simplex) under a uniform prior.
Matrix sample_reward_posterior(const env::GridWorld& world, const std::vector<std::string>& demo_actions,
                               const BayesianIrlOptions& options = {});

}  // namespace psd::algo
