// PPO-Clip with GAE and a learned state value (Schulman et al. 2016, 2017),
// full-batch in the manner of OpenAI Spinning Up's PPO.
#include "psd/algo/ppo.hpp"

#include <cmath>

#include "psd/algo/common/batched_rollout.hpp"
#include "psd/core/error.hpp"

namespace psd::algo {

void PpoOptions::validate() const {
  if (!(policy_learning_rate > 0) || !(value_learning_rate > 0)) throw InvalidArgument("PpoOptions: learning rates must be > 0");
  if (!(clip_ratio > 0 && clip_ratio < 1)) throw InvalidArgument("PpoOptions: clip_ratio must be in (0, 1)");
  if (!(gamma > 0 && gamma <= 1) || !(gae_lambda >= 0 && gae_lambda <= 1))
    throw InvalidArgument("PpoOptions: need gamma in (0, 1] and gae_lambda in [0, 1]");
  if (policy_epochs < 1 || value_epochs < 0 || value_warmup_epochs < 0 || !(target_kl > 0))
    throw InvalidArgument("PpoOptions: need policy_epochs >= 1, value_epochs >= 0, value_warmup_epochs >= 0, target_kl > 0");
}

void gae_advantages(const float* rewards, const float* values, int steps, double gamma, double lambda, float* advantages,
                    float* returns) {
  double next_value = 0, running_advantage = 0, running_return = 0;
  for (int t = steps - 1; t >= 0; --t) {
    const double delta = rewards[t] + gamma * next_value - values[t];
    running_advantage = delta + gamma * lambda * running_advantage;
    running_return = rewards[t] + gamma * running_return;
    advantages[t] = static_cast<float>(running_advantage);
    returns[t] = static_cast<float>(running_return);
    next_value = values[t];
  }
}

PpoUpdater::PpoUpdater(const GaussianMlp& policy, const PpoOptions& options, Rng& rng)
    : options_(options),
      value_(mlp_sizes(policy.observation_size(), options.value_hidden, 1), rng),
      policy_adam_(policy.num_parameters(), options.policy_learning_rate),
      value_adam_(value_.num_parameters(), options.value_learning_rate) {
  options_.validate();
}

PpoStats PpoUpdater::update(GaussianMlp& policy, const std::vector<env::Trajectory>& rollouts, const std::vector<VectorF>& rewards) {
  if (rollouts.empty() || rewards.size() != rollouts.size()) throw InvalidArgument("PpoUpdater: need one reward vector per rollout");
  const int no = policy.observation_size(), na = policy.action_size();
  MatrixF obs, act;
  VectorF unused;
  stack_steps(rollouts, std::vector<double>(rollouts.size(), 1.0), no, na, obs, act, unused);
  const auto n = obs.rows();
  // advantages and returns per episode from the current value estimates
  VectorF advantages(n), returns(n);
  PpoStats stats;
  auto estimate = [&] {
    const VectorF values = value_.forward(obs, value_ws_).col(0);
    stats.mean_return = 0;
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < rollouts.size(); ++i) {
      const int steps = rollouts[i].steps;
      if (rewards[i].size() != steps) throw InvalidArgument("PpoUpdater: rewards[" + std::to_string(i) + "] has the wrong length");
      gae_advantages(rewards[i].data(), values.data() + row, steps, options_.gamma, options_.gae_lambda,
                     advantages.data() + row, returns.data() + row);
      stats.mean_return += rewards[i].cast<double>().sum() / static_cast<double>(rollouts.size());
      row += steps;
    }
  };
  estimate();
  if (!value_fitted_) {
    // an untrained value net would make the first advantages mostly a function of time: fit it first
    fit_value(obs, returns, options_.value_warmup_epochs);
    estimate();
  }
  // normalised advantages (Spinning Up's advantage normalisation)
  const float mean = advantages.mean();
  const float sd = std::sqrt((advantages.array() - mean).square().mean());
  advantages = (advantages.array() - mean) / (sd > 1e-8f ? sd : 1.0f);

  // policy: maximise mean_t min(r_t A_t, clip(r_t, 1 - eps, 1 + eps) A_t), r_t = pi(a_t|s_t) / pi_old(a_t|s_t).
  // Its gradient is mean_t [unclipped_t] r_t A_t grad log pi(a_t|s_t); Adam descends, hence the minus sign.
  VectorF old_logp, logp, weights(n), grad(policy.num_parameters());
  policy.log_probs(obs, act, old_logp, &policy_ws_);
  const auto eps = static_cast<float>(options_.clip_ratio);
  const float inv_n = 1.0f / static_cast<float>(n);
  for (int epoch = 0; epoch < options_.policy_epochs; ++epoch) {
    policy.log_probs(obs, act, logp, &policy_ws_);
    const double kl = (old_logp - logp).cast<double>().mean();
    stats.approx_kl = kl;
    if (kl > 1.5 * options_.target_kl) break;
    int clipped = 0;
    for (Eigen::Index t = 0; t < n; ++t) {
      const float ratio = std::exp(logp[t] - old_logp[t]);
      const bool active = advantages[t] >= 0 ? ratio < 1 + eps : ratio > 1 - eps;  // the min picks the unclipped term
      clipped += (ratio > 1 + eps || ratio < 1 - eps) ? 1 : 0;
      weights[t] = active ? -ratio * advantages[t] * inv_n : 0.0f;
    }
    stats.clip_fraction = clipped * static_cast<double>(inv_n);
    grad.setZero();
    policy.weighted_log_prob(obs, act, weights, &grad, &policy_ws_);
    policy_adam_.step(policy.parameters(), grad);
    ++stats.policy_steps;
  }
  fit_value(obs, returns, options_.value_epochs);
  value_fitted_ = true;
  stats.value_loss = (value_.forward(obs, value_ws_).col(0) - returns).cast<double>().squaredNorm() / static_cast<double>(n);
  return stats;
}

void PpoUpdater::fit_value(const MatrixF& obs, const VectorF& returns, int epochs) {
  // minimise mean (V(s_t) - G_t)^2
  const auto n = obs.rows();
  const float inv_n = 1.0f / static_cast<float>(n);
  VectorF vgrad(value_.num_parameters());
  MatrixF dv(n, 1);
  for (int epoch = 0; epoch < epochs; ++epoch) {
    const Eigen::Map<MatrixF> v = value_.forward(obs, value_ws_);
    dv.col(0) = 2.0f * inv_n * (v.col(0) - returns);
    vgrad.setZero();
    value_.backward(dv, value_ws_, vgrad);
    value_adam_.step(value_.parameters(), vgrad);
  }
}

PpoTrainResult train_ppo(const env::Environment& env, const GaussianMlp& initial, const StepRewardFunction& reward,
                         const PpoTrainOptions& options) {
  if (options.iterations < 0 || options.rollouts < 1) throw InvalidArgument("PpoTrainOptions: need iterations >= 0 and rollouts >= 1");
  Rng rng(options.seed);
  PpoTrainResult result{initial, {}};
  PpoUpdater updater(result.policy, options.ppo, rng);
  std::vector<VectorF> rewards;
  for (int it = 0; it < options.iterations; ++it) {
    RolloutBatchOptions ro;
    ro.count = options.rollouts;
    ro.seed = Rng::child(options.seed, static_cast<std::uint64_t>(it)).next_u64();
    ro.record_positions = false;
    const std::vector<env::Trajectory> rollouts = collect_rollouts(env, result.policy, ro);
    rewards.assign(rollouts.size(), VectorF());
    reward(rollouts, rewards);
    result.log.push_back(updater.update(result.policy, rollouts, rewards));
  }
  return result;
}

}  // namespace psd::algo
