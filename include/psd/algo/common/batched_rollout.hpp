#pragma once
// Many rollouts of a Gaussian MLP policy at once: the environments step in
// lockstep, in blocks of at most max_live episodes, and the policy's forward
// pass runs on the batch of live episodes.
#include <cstdint>
#include <vector>

#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/env/trajectory.hpp"

namespace psd::algo {

struct RolloutBatchOptions {
  int count = 30;            // episodes
  std::uint64_t seed = 0;    // episode i uses child streams (seed, i) for the env and the action noise
  bool deterministic = false;  // use the policy mean instead of sampling
  bool record_positions = true;
  // when not empty: run only these episode indices (count is then ignored),
  // each with its child streams as above; a mixture of policies uses this
  std::vector<std::uint64_t> episodes;
  // episodes stepped together: at most this many environment states are alive
  // at once (memory), the rest follow in later blocks
  int max_live = 64;
};

// Episode i uses only its own child seeds and the policy acts on each row
// alone (GaussianMlp::mean_into), so it is the same episode, bit for bit,
// whatever the batch, the block size or its place in them: a rank's share of
// the episodes gives the episodes of the whole batch.
std::vector<env::Trajectory> collect_rollouts(const env::Environment& env, const GaussianMlp& policy,
                                         const RolloutBatchOptions& options);

// An action of a rollout: mean + sigma * N(0, 1) from `noise` per action
// dimension, `size` of them (the mean itself when deterministic); sigma the
// standard deviations (GaussianMlp::mean_std_into).
void noisy_action(const float* mean, const float* sigma, int size, Rng& noise, bool deterministic, float* action);

// The actions of episode `episode` of a rollout batch seeded `seed`, one
// observation at a time, bit for bit those collect_rollouts takes (the mean
// of the observation alone, its noise stream Rng::child(seed, 2 episode + 1)):
// for an environment stepped elsewhere, such as psd.train's Python loop.
class EpisodeActor {
 public:
  EpisodeActor(const GaussianMlp& policy, std::uint64_t seed, std::uint64_t episode, bool deterministic = false);
  int observation_size() const { return policy_.observation_size(); }
  int action_size() const { return policy_.action_size(); }
  // observation_size() floats in, action_size() floats out
  void act(const float* observation, float* action);

 private:
  GaussianMlp policy_;
  Rng noise_;
  bool deterministic_;
  MatrixF observation_, mean_, sigma_;
  MlpWorkspace workspace_;
};

// Stacks the observations and actions of trajectories into matrices, with a
// per-step weight equal to step_weight[i] for trajectory i.
void stack_steps(const std::vector<env::Trajectory>& trajectories, const std::vector<double>& step_weight, int obs_size,
                 int act_size, MatrixF& observations, MatrixF& actions, VectorF& weights);

}  // namespace psd::algo
