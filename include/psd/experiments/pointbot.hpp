#pragma once
// `psd reproduce pointbot`: behaviour cloning, GAIL, RAIL, InfoGAIL*, PSD
// (eq. 10 signal), PSD-alpha* and subdominance minimisation on Point Bot
// (Section 4.3): Table 2's Point Bot rows and Figures 8, 11 and 12, by the
// policy-experiment runner.
#include "psd/env/point_bot.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/experiments/registry.hpp"

namespace psd::experiments {

// The defaults of Appendix C.2 for Point Bot (docs/pointbot.md has the
// readings): 2000 PSD and 4000 PSD-alpha* iterations of 30 rollouts, Adam
// learning rate 3e-5, alpha learning rate 5e-4, lambda 1e-3; 1000 GAIL
// iterations; output results/pointbot.
PolicyExperimentOptions pointbot_options();

// Point Bot with its keyword options (the registry's: end_at_goal, horizon,
// noise; none: the headline's); one object per set of options, for the
// program's life. InvalidArgument for an unknown option.
const env::PointBot& pointbot_environment(const nlohmann::json& options = nlohmann::json::object());

// data_dir: folder with demos.csv, demos_steps.csv, the demos_noisy and
// demos_withheld pairs (episode=fixed-horizon: those of
// data_dir/fixed_horizon); empty: the scripted demonstrations are generated
// in memory (seeds 7 and 8).
// pointbot_experiment: the experiment's description under options.readings,
// its demonstrations read (for compute_policy_experiment); run_pointbot runs it.
PolicyExperiment pointbot_experiment(const PolicyExperimentOptions& options);
PolicyExperimentReport run_pointbot(const PolicyExperimentOptions& options);

// Point Bot's registry entry (registry.hpp): the environment from its
// options end_at_goal, horizon and noise, and this experiment.
EnvironmentEntry pointbot_entry();

}  // namespace psd::experiments
