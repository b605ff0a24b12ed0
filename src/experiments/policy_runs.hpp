#pragma once
// Internal: several Algorithm 1 runs of one experiment, trained in parallel
// with checkpoints, and their training-curve panels.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "psd/env/trajectory.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

struct PsdRun {
  std::string name;  // e.g. "PSD-alpha*"
  std::string file;  // e.g. "psd_alpha": checkpoints/<file>.json
  const SampleSet* demos;
  const algo::GaussianMlp* init;
  bool learn_alpha;
  int iterations;
  std::uint64_t stream;  // trains with Rng::child(seed, stream)
  algo::AlphaUpdate alpha_update = algo::AlphaUpdate::kAscent;  // with learn_alpha
  // the run's signal where it is not the experiment's (subdominance minimisation: kAverageSubdominance)
  std::optional<algo::PsdSignal> signal;
  std::uint64_t eval_stream = 0;  // the stream of its evaluation rollouts (policy experiments)
};

struct PsdRunSettings {
  algo::PsdTrainerOptions trainer;  // shared settings; iterations, alpha, signal, seed and checkpoints are set per run
  std::uint64_t seed = 0;           // run r trains with Rng::child(seed, runs[r].stream)
  bool standardize_features = false;  // each run's feature scale: standardized_feature_scale(*runs[r].demos)
  std::string checkpoint_dir;
  std::string live_log_dir;  // progress_<file>.csv grows there while run r trains (empty: none)
  bool resume = false;
  int jobs = 0;  // runs trained at once (0: hardware concurrency)
  RunProgress on_progress;
};

// The trainer options of `run` under `settings`: its iterations, alpha,
// signal, feature scale and seed (Rng::child(settings.seed, run.stream)); no
// checkpoint path.
algo::PsdTrainerOptions run_trainer_options(const PsdRun& run, const PsdRunSettings& settings);

// The runs on one work queue; results in the order of `runs`; rethrows the
// first failure. Subdominance minimisation (Ziebart et al. 2022) is a run
// with signal kAverageSubdominance.
std::vector<algo::PsdTrainResult> train_psd_runs(const env::Environment& env, const std::vector<PsdRun>& runs,
                                                 const PsdRunSettings& settings);

// `count` sampled rollouts of a policy for evaluation, seeded by `seed`.
std::vector<env::Trajectory> evaluation_rollouts(const env::Environment& env, const algo::GaussianMlp& policy, int count,
                                                  std::uint64_t seed);

// The selection objective (at the uniform alpha) per iteration and the best so
// far; the y axis is cut above the 98th percentile.
plot::Panel training_curve_panel(const std::string& name, const std::vector<algo::IterationLog>& log);

}  // namespace psd::experiments
