// One Algorithm 1 run from behaviour cloning or a given policy (psd train, psd.train).
#include "psd/experiments/train.hpp"

#include <cmath>
#include <filesystem>

#include "psd/core/error.hpp"

namespace psd::experiments {

void TrainOptions::validate() const {
  trainer.validate();
  if (bc_iterations < 1) throw InvalidArgument("TrainOptions.bc_iterations must be >= 1, got " + std::to_string(bc_iterations));
  for (int h : hidden)
    if (h < 1) throw InvalidArgument("TrainOptions.hidden: every layer size must be >= 1, got " + std::to_string(h));
  if (!(initial_std > 0) || !std::isfinite(initial_std))
    throw InvalidArgument("TrainOptions.initial_std must be a finite number > 0, got " + std::to_string(initial_std));
}

void TrainOptions::checkpoint_at(const std::string& path, bool resume) {
  if (resume && path.empty()) throw InvalidArgument("resume needs a checkpoint file to continue from (--checkpoint, checkpoint=)");
  trainer.checkpoint_path = path;
  trainer.resume_from = resume && std::filesystem::exists(path) ? path : "";
}

void TrainRunOptions::validate() const {
  train.validate();
  if (env.empty()) throw InvalidArgument("TrainRunOptions.env is empty (pointbot or reacher)");
  if (!env_options.is_object())
    throw InvalidArgument("TrainRunOptions.env_options: expected a JSON object of keyword options, got " + env_options.dump());
}

algo::GaussianMlp initial_policy(const env::Environment& env, const Demonstrations& demos,
                                 const std::optional<algo::GaussianMlp>& initial, const TrainOptions& options) {
  return initial_policy(env::spaces_of(env), env.name(), demos, initial, options);
}

algo::GaussianMlp initial_policy(const env::Spaces& spaces, const std::string& name, const Demonstrations& demos,
                                 const std::optional<algo::GaussianMlp>& initial, const TrainOptions& options) {
  options.validate();
  if (initial) {
    if (initial->observation_size() != spaces.observation_size || initial->action_size() != spaces.action_size)
      throw InvalidArgument("initial policy: it maps " + std::to_string(initial->observation_size()) + " observations to " +
                            std::to_string(initial->action_size()) + " actions; " + name + " has " +
                            std::to_string(spaces.observation_size) + " and " + std::to_string(spaces.action_size));
    return *initial;
  }
  // behaviour cloning once, on the root; the other ranks get its policy
  const distributed::Communicator& comm = options.trainer.communicator;
  std::string json;
  if (comm.is_root()) {
    algo::BehaviorCloningOptions bc;
    bc.iterations = options.bc_iterations;
    bc.hidden = options.hidden;
    bc.initial_std = options.initial_std;
    bc.policy_std = options.policy_std;
    bc.seed = options.trainer.seed;
    json = algo::behavior_cloning(demos.trajectories, spaces.observation_size, spaces.action_size, bc).policy.to_json();
  }
  comm.broadcast(json);
  return algo::GaussianMlp::from_json(json);
}

algo::PsdTrainResult train_on_demonstrations(const env::Environment& env, const Demonstrations& demos,
                                             const std::optional<algo::GaussianMlp>& initial, const TrainOptions& options,
                                             const algo::IterationCallback& on_iteration,
                                             const algo::RolloutFunction& rollouts_of) {
  options.validate();
  if (demos.trajectories.empty()) throw InvalidArgument("train: no demonstrations");
  const SampleSet demo_set = env::feature_set(env, demos.trajectories, demos.labels);
  const algo::GaussianMlp start = initial_policy(env, demos, initial, options);
  return algo::train_psd(env, demo_set, start, options.trainer, on_iteration, rollouts_of);
}

algo::PsdTrainResult train_on_demonstrations(const env::Spaces& spaces, const Demonstrations& demos,
                                             const std::optional<algo::GaussianMlp>& initial, const TrainOptions& options,
                                             const algo::IterationCallback& on_iteration,
                                             const algo::RolloutFunction& rollouts_of) {
  options.validate();
  spaces.validate();
  if (demos.trajectories.empty()) throw InvalidArgument("train: no demonstrations");
  const SampleSet demo_set = env::feature_set(spaces.feature_names, demos.trajectories, demos.labels);
  const algo::GaussianMlp start = initial_policy(spaces, "the environment", demos, initial, options);
  return algo::train_psd(spaces, demo_set, start, options.trainer, on_iteration, rollouts_of);
}

}  // namespace psd::experiments
