#pragma once
// `psd reproduce reacher`: BC, GAIL, RAIL, InfoGAIL*, PSD (eq. 11 signal),
// PSD-alpha* and subdominance minimisation on the two-target MuJoCo Reacher
// (Section 4.3): Table 2's Reacher rows and the Reacher panels of Figure 8,
// by the policy-experiment runner.
#include "psd/experiments/policy_experiment.hpp"
#include "psd/experiments/registry.hpp"

namespace psd::experiments {

// The defaults of Appendix C.2 for Reacher (docs/reacher.md has the
// readings): 400 PSD and 1000 PSD-alpha* iterations of 60 rollouts, Adam
// learning rate 3e-3, alpha learning rate 1e-2, lambda 1000; 300 GAIL
// iterations; output results/reacher.
PolicyExperimentOptions reacher_options();

// data_dir (required): folder with demos.csv, demos_withheld.csv and their
// _steps.csv (psd generate reacher); expert-p=shared reads data_dir/shared_p.
// reacher_experiment: the experiment's description under options.readings,
// its demonstrations read (for compute_policy_experiment); run_reacher runs it.
PolicyExperiment reacher_experiment(const PolicyExperimentOptions& options);
PolicyExperimentReport run_reacher(const PolicyExperimentOptions& options);

// The Reacher's registry entry (registry.hpp): the environment (no options)
// and this experiment, which needs the shipped demonstrations.
EnvironmentEntry reacher_entry();

}  // namespace psd::experiments
