#pragma once
// Generative adversarial imitation learning (Ho & Ermon 2016) and its
// risk-averse variant RAIL (Santara et al. 2018). A discriminator D(s, a),
// an MLP on the standardised (observation, action), is trained with binary
// cross-entropy to tell the policy's steps (label 1) from the
// demonstrations' (label 0); log D(s, a) is the per-step cost and the policy
// is improved by PPO on the reward -log D. RAIL adds CVaR_alpha of the
// trajectory cost C(xi) = sum_t log D(s_t, a_t) to the objective.
//
// Episodes that end early (Point Bot's goal) continue in an absorbing state
// until the horizon, as in Kostrikov et al. (2019): the discriminator sees
// it as one more input (a flag column) and its cost counts once per
// remaining step. Without it the positive reward -log D pays the policy for
// never reaching the goal (docs/baselines.md).
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/algo/common/mlp.hpp"
#include "psd/env/trajectory.hpp"
#include "psd/algo/ppo.hpp"
#include "psd/env/environment.hpp"

namespace psd::algo {

// The per-step cost made from the discriminator's output D = sigmoid(logit).
enum class GailCost {
  kLogD,   // log D (Ho & Ermon 2016); the reward -log D vanishes where D is near 1
  kLogit,  // log D - log(1 - D) = logit (the f-divergence / AIRL form), which does not
};

// D(s, a) = sigmoid(logit), the probability that a step is the policy's.
class Discriminator {
 public:
  // inputs are standardised by the per-column mean and standard deviation of
  // `reference` (the demonstrations' steps; columns with zero spread are only centred)
  Discriminator(const MatrixF& reference, std::vector<int> hidden, double learning_rate, Rng& rng);

  // one Adam step on the class-balanced, row-weighted binary cross-entropy
  //   -sum_p w_p log D / sum w_p - sum_e w_e log(1 - D) / sum w_e;
  // returns the loss before the step
  double train_step(const MatrixF& policy_inputs, const VectorF& policy_weights, const MatrixF& expert_inputs,
                    const VectorF& expert_weights);
  VectorF logits(const MatrixF& inputs) const;
  // per-step cost: log D (<= 0, near 0 where the discriminator is sure a step
  // is the policy's) or the logit
  VectorF costs(const MatrixF& inputs, GailCost form = GailCost::kLogD) const;

  const Mlp& network() const { return net_; }
  Mlp& network() { return net_; }
  Adam& adam() { return adam_; }

 private:
  Mlp net_;
  Adam adam_;
  VectorF shift_, scale_;
  MlpWorkspace ws_;
  MatrixF standardise(const MatrixF& inputs) const;
};

// RAIL's CVaR term as rewards added to each trajectory's last step:
//   -weight / (1 - alpha) (C_i - nu)_+,  nu = the empirical alpha-quantile (VaR) of the costs.
// Its policy gradient is -weight times the gradient of CVaR_alpha(C) with nu
// held at the VaR (Rockafellar & Uryasev 2000), so steps towards it lower
// the cost of the worst 1 - alpha of the trajectories.
std::vector<double> cvar_terminal_rewards(const std::vector<double>& trajectory_costs, double alpha, double weight);

// The empirical CVaR_alpha: the mean of the costs at or above the
// alpha-quantile (the worst 1 - alpha share, fractional at the boundary).
double empirical_cvar(std::vector<double> costs, double alpha);

struct GailOptions {
  int iterations = 300;
  int rollouts = 30;                          // episodes per iteration
  PpoOptions ppo;                             // the policy step
  std::vector<int> discriminator_hidden{64, 64};
  double discriminator_learning_rate = 3e-4;
  int discriminator_steps = 5;                // Adam steps per iteration, full batch
  GailCost cost = GailCost::kLogD;
  // RAIL: cvar_weight > 0 adds cvar_weight * CVaR_alpha of the trajectory cost
  double cvar_weight = 0;
  double cvar_alpha = 0.9;
  bool absorbing_states = true;               // continue early-ending episodes in an absorbing state
  std::uint64_t seed = 0;
  int checkpoint_every = 50;                  // iterations between checkpoints (0: never)
  std::string checkpoint_path;                // JSON checkpoint (temp + rename)
  std::string resume_from;                    // checkpoint to continue from
  void validate() const;
};

struct GailIterationLog {
  int iteration = 0;
  double discriminator_loss = 0;   // before this iteration's discriminator steps
  double policy_accuracy = 0;      // share of the policy's steps with D > 1/2, after the steps
  double expert_accuracy = 0;      // share of the demonstrations' steps with D < 1/2
  double mean_cost = 0;            // mean trajectory cost sum_t log D (absorbing steps included)
  double cvar_cost = 0;            // CVaR_alpha of the trajectory cost
  double pareto_min = 0, pareto_avg = 0;  // of the rollouts against the demonstrations' features
  PpoStats ppo;
  Vector mean_features;
  double seconds = 0;
};

struct GailResult {
  GaussianMlp policy;  // after the last iteration (GAIL has no objective to pick a best one by)
  Mlp discriminator;
  std::vector<GailIterationLog> log;  // every iteration, those before a resume restored from the checkpoint
};

using GailCallback = std::function<void(const GailIterationLog&)>;

// demos: demonstration trajectories (observations, actions and features);
// initial: the starting policy (Section 4.3: behaviour cloning).
GailResult train_gail(const env::Environment& env, const std::vector<env::Trajectory>& demos, const GaussianMlp& initial,
                      const GailOptions& options, const GailCallback& on_iteration = {});

}  // namespace psd::algo
