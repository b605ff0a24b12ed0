#pragma once
// One run of policy-model PSD (Algorithm 1) on demonstrations of a built-in
// environment, from behaviour cloning or a given policy: what `psd train` and
// `psd.train` both call, so that the same seed gives the same policy from
// either.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/env/point_bot.hpp"
#include "psd/experiments/demonstrations.hpp"

namespace psd::experiments {

struct TrainOptions {
  // iterations, rollouts, learning rates, lambda, margin, signal, alpha,
  // seed, checkpoints and the communicator of Algorithm 1
  algo::PsdTrainerOptions trainer;
  // behaviour cloning's Adam steps when no initial policy is given; it is
  // seeded with trainer.seed and runs on the root (every rank gets its policy)
  int bc_iterations = algo::BehaviorCloningOptions{}.iterations;
  // the policy behaviour cloning makes (algo::BehaviorCloningOptions, GaussianMlp): the paper's 4 x 64 tanh
  // network, its initial standard deviation, and where the standard deviation comes from
  std::vector<int> hidden = algo::BehaviorCloningOptions{}.hidden;
  float initial_std = algo::BehaviorCloningOptions{}.initial_std;
  algo::PolicyStd policy_std = algo::BehaviorCloningOptions{}.policy_std;
  void validate() const;  // InvalidArgument naming the field
  // Checkpoints written to `path` (empty: none); with `resume`, the run
  // continues from that file when it exists and starts afresh when it does
  // not (psd train --checkpoint/--resume, psd.train(checkpoint=, resume=)).
  // InvalidArgument for resume without a path.
  void checkpoint_at(const std::string& path, bool resume);
};

// What one `psd train` run (or psd.train on a built-in environment) reads:
// the environment by name with its keyword options, the demonstrations, the
// initial policy and the options. Its JSON form is config.json's "options"
// (run_config.hpp).
struct TrainRunOptions {
  std::string env = env::kPointBotName;  // a registered environment (registry.hpp): pointbot, or reacher with MuJoCo
  // the environment's keyword options (registry.hpp's make; the Reacher's {"layout": 60} is the headline
  // data's); an object, checked by the environment when it is made
  nlohmann::json env_options = nlohmann::json::object();
  std::string demos;             // <stem>.csv beside <stem>_steps.csv; empty: the shipped data/<env>/demos.csv
  std::string init;              // initial policy (psd-gaussian-mlp-1 JSON); empty: behaviour cloning
  TrainOptions train;
  void validate() const;  // InvalidArgument naming the field
};

// The initial policy: `initial` when given, else behaviour cloning on the
// demonstrations' steps (BehaviorCloningOptions with bc_iterations and seed
// trainer.seed, on the root, broadcast to the other ranks).
algo::GaussianMlp initial_policy(const env::Environment& env, const Demonstrations& demos,
                                 const std::optional<algo::GaussianMlp>& initial, const TrainOptions& options);
// The same for an environment known by its spaces (`name` in messages).
algo::GaussianMlp initial_policy(const env::Spaces& spaces, const std::string& name, const Demonstrations& demos,
                                 const std::optional<algo::GaussianMlp>& initial, const TrainOptions& options);

// Algorithm 1 from initial_policy() against the demonstrations' features
// (env::feature_set with their labels). on_iteration: as for algo::train_psd
// (the root's answer stops every rank); rollouts_of: as for algo::train_psd
// (empty: the environment's own batched rollouts).
algo::PsdTrainResult train_on_demonstrations(const env::Environment& env, const Demonstrations& demos,
                                             const std::optional<algo::GaussianMlp>& initial, const TrainOptions& options,
                                             const algo::IterationCallback& on_iteration = {},
                                             const algo::RolloutFunction& rollouts_of = {});
// The same for an environment stepped elsewhere (psd.train's Python loop),
// known by its spaces: rollouts_of is required.
algo::PsdTrainResult train_on_demonstrations(const env::Spaces& spaces, const Demonstrations& demos,
                                             const std::optional<algo::GaussianMlp>& initial, const TrainOptions& options,
                                             const algo::IterationCallback& on_iteration,
                                             const algo::RolloutFunction& rollouts_of);

}  // namespace psd::experiments
