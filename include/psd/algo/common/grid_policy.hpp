#pragma once
// Shared pieces of the grid-world baselines: time-dependent stochastic
// policies, their exact trajectory feature distributions, and the occupancy
// measure linear program of a finite-horizon grid MDP (LPAL, BROIL).
#include <vector>

#include "psd/core/sample_set.hpp"
#include "psd/env/grid_world.hpp"
#include "psd/solvers/clp_qp.hpp"

namespace psd::algo {

// pi(a | s, t): probabilities[(t * cells + s) * 4 + a], t < horizon.
struct GridPolicy {
  int horizon = 0, cells = 0;
  std::vector<double> probabilities;
  double prob(int t, int s, int a) const { return probabilities[(static_cast<std::size_t>(t) * cells + s) * env::kNumGridActions + a]; }
};

struct TrajectoryDistribution {
  SampleSet trajectories;  // distinct (white, red) vectors of goal-reaching trajectories, probabilities renormalised
  double reach_probability = 0;  // probability of reaching the goal within the horizon
};

// Exact distribution of the features of the trajectories `policy` generates
// (dynamic programming over (t, cell, features)); throws InvalidArgument if
// the policy never reaches the goal.
TrajectoryDistribution trajectory_distribution(const env::GridWorld& world, const GridPolicy& policy);

// The occupancy-measure program: variables x(t, s, a) >= 0 (index
// (t * cells + s) * 4 + a) followed by `extra` free-to-define variables;
// rows: flow conservation from the start and "all mass enters the goal by
// the horizon". expected_features(k) gives the coefficients of
// E[f_k] = sum x(t,s,a) phi_k(step(s, a)) over the first num_occupancy vars.
struct OccupancyProgram {
  solvers::QuadraticProgram program;
  int num_occupancy = 0;
  Matrix feature_coefficients;  // K x num_occupancy
};
OccupancyProgram occupancy_program(const env::GridWorld& world, int extra);

// pi = x / sum_a x (uniform where a state has no occupancy).
GridPolicy policy_from_occupancy(const env::GridWorld& world, const Vector& x);

}  // namespace psd::algo
