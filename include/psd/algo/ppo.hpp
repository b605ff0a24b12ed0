#pragma once
// Proximal policy optimisation (Schulman et al. 2017) for the Gaussian MLP
// policy: the clipped surrogate objective, a state-value network, and
// generalised advantage estimation (Schulman et al. 2016). Rewards are given
// per step by the caller (GAIL's discriminator, or a task's own reward), so
// the same updater serves GAIL, RAIL and InfoGAIL*. Episodes are finite
// horizon: the value after an episode's last step is zero.
#include <cstdint>
#include <functional>
#include <vector>

#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/algo/common/mlp.hpp"
#include "psd/env/trajectory.hpp"
#include "psd/env/environment.hpp"

namespace psd::algo {

struct PpoOptions {
  double policy_learning_rate = 3e-4;  // Adam on the policy
  double value_learning_rate = 1e-3;   // Adam on the value network
  double clip_ratio = 0.2;             // epsilon of the clipped surrogate
  double gamma = 0.99;                 // discount
  double gae_lambda = 0.97;            // GAE lambda
  int policy_epochs = 20;              // full-batch policy steps per update, stopped early when
  double target_kl = 0.01;             //   the approximate KL to the rollout policy exceeds 1.5 target_kl
  int value_epochs = 40;               // full-batch value steps per update
  int value_warmup_epochs = 200;       // value steps on the first batch before its advantages are computed
  std::vector<int> value_hidden{64, 64};
  void validate() const;
};

// GAE advantages and discounted returns-to-go for one episode of `steps`
// rewards and values (the value after the last step is zero).
void gae_advantages(const float* rewards, const float* values, int steps, double gamma, double lambda, float* advantages,
                    float* returns);

struct PpoStats {
  double mean_return = 0;      // undiscounted sum of rewards per episode, averaged
  double approx_kl = 0;        // mean (log pi_old - log pi_new) after the policy steps
  int policy_steps = 0;        // policy epochs run before the KL stop
  double clip_fraction = 0;    // share of steps whose ratio ended outside [1 - eps, 1 + eps]
  double value_loss = 0;       // mean squared error of the value net after its steps
};

// The value network, both optimisers and the update rule. The value net
// sees the observations (observation_size inputs).
class PpoUpdater {
 public:
  PpoUpdater(const GaussianMlp& policy, const PpoOptions& options, Rng& rng);
  // One PPO update of `policy` from its own rollouts and their per-step
  // rewards (rewards[i] has rollouts[i].steps entries).
  PpoStats update(GaussianMlp& policy, const std::vector<env::Trajectory>& rollouts, const std::vector<VectorF>& rewards);

  const Mlp& value() const { return value_; }
  // true once the value net has been fitted (after the first update, or when restored from a checkpoint)
  bool value_fitted() const { return value_fitted_; }
  void set_value_fitted(bool fitted) { value_fitted_ = fitted; }
  // for checkpoints
  Mlp& value() { return value_; }
  Adam& policy_adam() { return policy_adam_; }
  Adam& value_adam() { return value_adam_; }

 private:
  PpoOptions options_;
  Mlp value_;
  Adam policy_adam_, value_adam_;
  MlpWorkspace policy_ws_, value_ws_;
  bool value_fitted_ = false;
  void fit_value(const MatrixF& obs, const VectorF& returns, int epochs);
};

// rewards[i] for each rollout i (rollouts[i].steps entries each)
using StepRewardFunction = std::function<void(const std::vector<env::Trajectory>& rollouts, std::vector<VectorF>& rewards)>;

struct PpoTrainOptions {
  int iterations = 100;
  int rollouts = 30;  // episodes per iteration
  PpoOptions ppo;
  std::uint64_t seed = 0;
};

struct PpoTrainResult {
  GaussianMlp policy;
  std::vector<PpoStats> log;
};

// PPO on a fixed reward function: collect, reward, update, repeated.
PpoTrainResult train_ppo(const env::Environment& env, const GaussianMlp& initial, const StepRewardFunction& reward,
                         const PpoTrainOptions& options);

}  // namespace psd::algo
