// Bayesian IRL by random-walk Metropolis on the simplex coordinate of the
// cost weights (Ramachandran & Amir 2007), as BROIL (Brown et al. 2020) uses.
#include "psd/algo/bayesian_irl.hpp"

#include <algorithm>
#include <cmath>

#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"

namespace psd::algo {

using env::kNumGridActions;

void BayesianIrlOptions::validate() const {
  if (!(beta > 0)) throw InvalidArgument("BayesianIrlOptions.beta must be > 0");
  if (num_steps < 1 || burn_in < 0 || burn_in >= num_steps || thin < 1)
    throw InvalidArgument("BayesianIrlOptions: need num_steps > burn_in >= 0 and thin >= 1");
  if (!(proposal_std > 0)) throw InvalidArgument("BayesianIrlOptions.proposal_std must be > 0");
}

std::vector<double> optimal_q(const env::GridWorld& world, const Vector& theta, double unreached_cost) {
  const int h = world.horizon(), cells = world.num_cells();
  std::vector<double> q(static_cast<std::size_t>(h) * cells * kNumGridActions);
  std::vector<double> v_next(cells, -unreached_cost), v(cells);
  for (int t = h - 1; t >= 0; --t) {
    for (int s = 0; s < cells; ++s) {
      double best = -INFINITY;
      for (int a = 0; a < kNumGridActions; ++a) {
        const int to = world.step(s, a);
        const double value = -theta.dot(world.step_features(to)) + (to == world.goal() ? 0.0 : v_next[to]);
        q[(static_cast<std::size_t>(t) * cells + s) * kNumGridActions + a] = value;
        best = std::max(best, value);
      }
      v[s] = best;
    }
    std::swap(v, v_next);
  }
  return q;
}

double demo_log_likelihood(const env::GridWorld& world, const std::vector<std::string>& demo_actions,
                           const Vector& theta, const BayesianIrlOptions& options) {
  const std::vector<double> q = optimal_q(world, theta, options.unreached_cost);
  const int cells = world.num_cells();
  double ll = 0;
  for (const auto& actions : demo_actions) {
    int cell = world.start();
    for (std::size_t t = 0; t < actions.size(); ++t) {
      const int a = static_cast<int>(std::find(env::kGridActionLetters, env::kGridActionLetters + kNumGridActions, actions[t]) -
                                     env::kGridActionLetters);
      if (a >= kNumGridActions) throw InvalidArgument("demo_log_likelihood: unknown action in '" + actions + "'");
      const double* row = &q[(t * cells + cell) * kNumGridActions];
      double mx = -INFINITY;
      for (int b = 0; b < kNumGridActions; ++b) mx = std::max(mx, options.beta * row[b]);
      double z = 0;
      for (int b = 0; b < kNumGridActions; ++b) z += std::exp(options.beta * row[b] - mx);
      ll += options.beta * row[a] - mx - std::log(z);
      cell = world.step(cell, a);
    }
  }
  return ll;
}

Matrix sample_reward_posterior(const env::GridWorld& world, const std::vector<std::string>& demo_actions,
                               const BayesianIrlOptions& options) {
  options.validate();
  Rng rng(options.seed);
  auto theta_of = [](double u) {
    Vector t(2);
    t << u, 1 - u;
    return t;
  };
  double u = 0.5;
  double ll = demo_log_likelihood(world, demo_actions, theta_of(u), options);
  std::vector<double> kept;
  for (int step = 0; step < options.num_steps; ++step) {
    // symmetric random walk reflected into [0, 1]
    double proposal = u + options.proposal_std * rng.normal();
    while (proposal < 0 || proposal > 1) proposal = proposal < 0 ? -proposal : 2 - proposal;
    const double ll_new = demo_log_likelihood(world, demo_actions, theta_of(proposal), options);
    if (std::log(rng.uniform()) < ll_new - ll) {
      u = proposal;
      ll = ll_new;
    }
    if (step >= options.burn_in && (step - options.burn_in) % options.thin == 0) kept.push_back(u);
  }
  Matrix samples(static_cast<Eigen::Index>(kept.size()), 2);
  for (std::size_t i = 0; i < kept.size(); ++i) samples.row(static_cast<Eigen::Index>(i)) = theta_of(kept[i]).transpose();
  return samples;
}

}  // namespace psd::algo
