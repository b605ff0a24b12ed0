#pragma once
// Policy-model PSD, Algorithm 1: each iteration collects rollouts, matches
// them to the demonstrations by quadratically regularised transport with the
// subdominance cost (eq. 8 with the paper's MOSEK lambda), turns the matching
// into per-rollout signals (eq. 10 or 11) and takes a REINFORCE step on
// sum_i a_i sum_t log pi(a_t | s_t). Optionally alpha is learned jointly
// (PSD-alpha*). The best policy by the lowest matching objective is kept.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/algo/common/psd_signal.hpp"
#include "psd/core/sample_set.hpp"
#include "psd/env/environment.hpp"

namespace psd::algo {

struct PsdTrainerOptions {
  int iterations = 2000;          // Algorithm 1 iterations (C.2: 2000; PSD-alpha*: 4000)
  int rollouts = 30;              // rollouts per iteration (C.2: 30)
  double learning_rate = 3e-5;    // Adam on the policy (C.2: 3e-5)
  double margin = 1e-3;           // subdominance beta (C.2: 0.001)
  double lambda = 1e-3;           // quadratic regularisation of the matching (C.2: 0.001)
  PsdSignal signal = PsdSignal::kDemoNormalization;
  bool learn_alpha = false;       // PSD-alpha*
  double alpha_learning_rate = 5e-4;  // Adam on alpha (C.2: 5e-4)
  double alpha_floor = 0.1;       // alpha kept on {sum alpha = 1, alpha >= floor}
  // per-feature normalisation of the subdominance: alpha_eff = alpha * scale.
  // Empty: scale_k = K / spread_k with spread the demonstrations' standard
  // deviation of feature k (their mean absolute value if it is zero).
  Vector feature_scale;
  std::uint64_t seed = 0;
  int checkpoint_every = 100;     // iterations between checkpoints (0: never)
  std::string checkpoint_path;    // JSON checkpoint written there (temp + rename)
  std::string resume_from;        // checkpoint to resume from (empty: start fresh)
  void validate() const;
};

struct IterationLog {
  int iteration = 0;
  double objective = 0;       // regularised matching objective <gamma, C> + lambda ||gamma||^2
  double matched = 0;         // <gamma, C>
  double best_objective = 0;
  double pareto_min = 0, pareto_avg = 0;  // of this iteration's rollouts against the demos
  double marginal_error = 0;  // of the regularised matching
  Vector mean_features;
  Vector alpha;
  double rollout_seconds = 0, matching_seconds = 0, update_seconds = 0;
};

struct PsdTrainResult {
  GaussianMlp best_policy;
  GaussianMlp final_policy;
  Vector best_alpha;
  int best_iteration = 0;
  double best_objective = 0;
  std::vector<IterationLog> log;  // every iteration, those before a resume restored from the checkpoint
};

using IterationCallback = std::function<void(const IterationLog&)>;

// demos: the demonstration features (cost sense, the env's feature names).
PsdTrainResult train_psd(const env::Environment& env, const SampleSet& demos, const GaussianMlp& initial,
                         const PsdTrainerOptions& options, const IterationCallback& on_iteration = {});

// The default feature scale described in PsdTrainerOptions::feature_scale.
Vector default_feature_scale(const SampleSet& demos);

}  // namespace psd::algo
