#pragma once
// `psd reproduce reacher`: BC, GAIL, RAIL, InfoGAIL*, PSD (eq. 11 signal),
// PSD-alpha* and subdominance minimisation on the two-target MuJoCo Reacher
// (Section 4.3): Table 2's Reacher rows and the Reacher panels of Figure 8,
// by the policy-experiment runner.
#include "psd/experiments/policy_experiment.hpp"

namespace psd::experiments {

// The defaults of Appendix C.2 for Reacher (docs/reacher.md has the
// readings): 400 PSD and 1000 PSD-alpha* iterations of 60 rollouts, Adam
// learning rate 3e-3, alpha learning rate 1e-2, lambda 0.01 (the paper:
// 1000); 300 GAIL iterations; output results/reacher.
PolicyExperimentOptions reacher_options();

// data_dir (required): folder with demos.csv and demos_steps.csv (psd generate reacher).
PolicyExperimentReport run_reacher(const PolicyExperimentOptions& options);

}  // namespace psd::experiments
