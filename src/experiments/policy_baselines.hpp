#pragma once
// Internal: the adversarial baselines of the policy-model experiments —
// GAIL, RAIL and InfoGAIL* — trained with checkpoints, their training logs
// and their curves.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "psd/algo/gail.hpp"
#include "psd/algo/infogail_oracle.hpp"
#include "policy_runs.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/experiments/policy_row.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

struct BaselineSettings {
  algo::GailOptions gail;           // shared by the runs; seed, checkpoints and the CVaR weight are set per run
  double rail_cvar_weight = 0.5;    // RAIL's weight of CVaR_alpha (alpha: gail.cvar_alpha)
  algo::BehaviorCloningOptions bc;  // InfoGAIL*'s per-mode initialisation (infogail-init=per-mode)
  std::optional<algo::GaussianMlp> infogail_initial;  // InfoGAIL*'s start for every mode (the headline: the seed's BC)
  std::uint64_t seed = 0;           // GAIL, RAIL and InfoGAIL* train with Rng::child(seed, their stream)
  std::uint64_t gail_stream = 0, rail_stream = 0, infogail_stream = 0;  // set by each learner's row (its train stream)
  std::string checkpoint_dir;       // gail.json, rail.json, infogail_<mode>.json
  std::string live_log_dir;         // progress_<run>.csv grows there while a run trains (empty: none)
  bool resume = false;
  int jobs = 0;
  RunProgress on_progress;
};

// Baseline settings sharing the PSD runs' seed, checkpoint folder, resume
// flag, jobs and progress; `iterations` and `rollouts` per run (the streams
// are set by each learner's row).
BaselineSettings baseline_settings(const PsdRunSettings& psd, const algo::BehaviorCloningOptions& bc, int iterations,
                                   int rollouts);

// The options of GAIL (rail = false) or RAIL under `settings`: its seed
// (Rng::child(seed, its stream)), RAIL's CVaR weight, and its checkpoint
// <checkpoint_dir>/<gail|rail>.json (resumed from with settings.resume).
algo::GailOptions adversarial_options(const BaselineSettings& settings, bool rail);
// InfoGAIL*'s options under `settings`: per-mode behaviour cloning, GAIL per
// mode from Rng::child(seed, infogail_stream), checkpoints in checkpoint_dir.
algo::OracleInfoGailOptions infogail_options(const BaselineSettings& settings);

// GAIL (rail = false) or RAIL from `bc_policy`, with gail_stream or
// rail_stream, checkpoints <checkpoint_dir>/gail.json or rail.json.
algo::GailResult train_adversarial(const env::Environment& env, const std::vector<env::Trajectory>& demos,
                                   const algo::GaussianMlp& bc_policy, const BaselineSettings& settings, bool rail);

struct InfoGailRun {
  algo::OracleInfoGailResult result;
  std::vector<std::string> names;  // "InfoGAIL* (<mode>)"
};

// InfoGAIL*: per-mode behaviour cloning, then GAIL per mode (stream infogail_stream).
InfoGailRun train_infogail(const env::Environment& env, const std::vector<env::Trajectory>& demos,
                           const std::vector<std::string>& labels, const BaselineSettings& settings);

// progress_<gail|rail>.csv and <gail|rail>.json
std::vector<TextFile> adversarial_files(const env::Environment& env, const algo::GailResult& run, bool rail);
// progress_infogail_<mode>.csv per mode and infogail.json (the mode mixture)
std::vector<TextFile> infogail_files(const env::Environment& env, const InfoGailRun& run);

// `count` sampled rollouts of a mode mixture for evaluation, seeded by `seed`.
std::vector<env::Trajectory> mixture_evaluation_rollouts(const env::Environment& env, const algo::ModeMixture& mixture,
                                                          int count, std::uint64_t seed);

// The summary lines on the baselines of Table 2 beside table2_claims: GAIL
// and RAIL collapse to one mode, InfoGAIL* keeps the modes' proportions but
// not the best demonstrations.
// `share_name` describes PolicyRow::mode_share (e.g. "obstacle-free share").
std::vector<Claim> baseline_claims(const std::vector<PolicyRow>& table, const std::string& share_name);

// progress_<learner>.csv of an adversarial run: one row per iteration.
std::string gail_progress_csv(const std::vector<algo::GailIterationLog>& log, const std::vector<std::string>& feature_names);
// its header line and one row (each with its newline)
std::string gail_progress_header(const std::vector<std::string>& feature_names);
std::string gail_progress_row(const algo::GailIterationLog& log);

// The rollouts' average and minimum Pareto dominance of the demonstrations per iteration.
plot::Panel gail_curve_panel(const std::string& name, const std::vector<algo::GailIterationLog>& log);

}  // namespace psd::experiments
