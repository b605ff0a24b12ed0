#pragma once
// `psd reproduce pointbot`: behaviour cloning, GAIL, RAIL, InfoGAIL*, PSD
// (eq. 10 signal), PSD-alpha* and subdominance minimisation on Point Bot
// (Section 4.3): Table 2's Point Bot rows and Figures 8, 11 and 12, by the
// policy-experiment runner.
#include "psd/experiments/policy_experiment.hpp"

namespace psd::experiments {

// The defaults of Appendix C.2 for Point Bot (docs/pointbot.md has the
// readings): 2000 PSD and 4000 PSD-alpha* iterations of 30 rollouts, Adam
// learning rate 3e-4 (the paper: 3e-5), alpha learning rate 5e-4, lambda
// 1e-3; 1000 GAIL iterations; output results/pointbot.
PolicyExperimentOptions pointbot_options();

// data_dir: folder with demos.csv, demos_steps.csv and the demos_noisy pair;
// empty: the scripted demonstrations are generated in memory (seed 7).
PolicyExperimentReport run_pointbot(const PolicyExperimentOptions& options);

}  // namespace psd::experiments
