#pragma once
// InfoGAIL* — the paper's oracle variant of InfoGAIL (Li et al. 2017): the
// mode of every demonstration is given (its label), one GAIL policy is
// trained per mode, each from a given initial policy (Section 4.3: the
// behaviour cloning policy of all demonstrations) or from behaviour cloning
// on that mode's demonstrations, and the imitator is the mixture that picks
// mode m with probability (demonstrations of m) / (all demonstrations) per
// episode.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/common/batched_rollout.hpp"
#include "psd/algo/gail.hpp"

namespace psd::algo {

struct ModeMixture {
  std::vector<std::string> modes;
  std::vector<GaussianMlp> policies;  // one per mode
  std::vector<double> weights;        // mixture proportions, summing to 1
  void validate() const;              // InvalidArgument unless sizes agree and weights are a distribution
  // JSON: {"format": "psd-mode-mixture-1", "modes": [...], "weights": [...], "policies": [<psd-gaussian-mlp-1>...]}
  std::string to_json() const;
  static ModeMixture from_json(const std::string& text);
};

// The mode of each of `count` episodes, drawn independently from the
// weights; episode i uses the child stream (seed, i).
std::vector<int> sample_modes(const std::vector<double>& weights, int count, std::uint64_t seed);

// options.count episodes of the mixture: episode i runs the policy of mode
// sample_modes(weights, count, seed)[i] with the episode seeds that
// collect_rollouts gives episode i. `modes`, when given, receives those modes.
std::vector<env::Trajectory> collect_mixture_rollouts(const env::Environment& env, const ModeMixture& mixture,
                                                 const RolloutBatchOptions& options, std::vector<int>* modes = nullptr);

// The demonstrations of each label, labels in order of first appearance.
struct ModeSplit {
  std::vector<std::string> modes;
  std::vector<std::vector<env::Trajectory>> demos;  // per mode
  std::vector<double> weights;                 // demonstrations of the mode / all
};
ModeSplit split_by_mode(const std::vector<env::Trajectory>& demos, const std::vector<std::string>& labels);

struct OracleInfoGailOptions {
  // every mode's GAIL starts from this policy (the paper's start: behaviour
  // cloning of all demonstrations); empty: behaviour cloning on the mode's
  // demonstrations with `bc`
  std::optional<GaussianMlp> initial;
  BehaviorCloningOptions bc;  // the per-mode initialisation (without `initial`)
  GailOptions gail;           // per mode; its seed, checkpoint_path and resume_from are set per mode
  std::uint64_t seed = 0;     // mode m trains with Rng::child(seed, m)
  int jobs = 1;               // modes trained at once
  std::string checkpoint_dir; // when set: <dir>/infogail_<mode>.json per mode
  bool resume = false;        // continue from those checkpoints when they exist
  void validate() const;  // InvalidArgument naming the field; an initial policy of another shape is refused by train_infogail_oracle
};

struct OracleInfoGailResult {
  ModeMixture mixture;
  std::vector<GailResult> runs;  // per mode
};

// on_iteration(mode index, log) is called from the training threads, one call at a time.
OracleInfoGailResult train_infogail_oracle(const env::Environment& env, const std::vector<env::Trajectory>& demos,
                                           const std::vector<std::string>& labels, const OracleInfoGailOptions& options,
                                           const std::function<void(int, const GailIterationLog&)>& on_iteration = {});

}  // namespace psd::algo
