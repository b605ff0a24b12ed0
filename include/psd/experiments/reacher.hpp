#pragma once
// `psd reproduce reacher`: BC, GAIL, RAIL, InfoGAIL*, PSD (eq. 11 signal),
// PSD-alpha* and subdominance minimisation on the two-target MuJoCo Reacher
// (Section 4.3): Table 2's Reacher rows and the Reacher panels of Figure 8,
// by the policy-experiment runner.
#include <nlohmann/json.hpp>

#include "psd/env/reacher.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/experiments/registry.hpp"

namespace psd::experiments {

// The defaults of Appendix C.2 for Reacher (docs/reacher.md has the
// readings): 400 PSD and 1000 PSD-alpha* iterations of 60 rollouts, Adam
// learning rate 3e-3, alpha learning rate 1e-2, lambda 1000; 300 GAIL
// iterations; output results/reacher.
PolicyExperimentOptions reacher_options();

// data_dir (required): folder with demos.csv, demos_withheld.csv and their
// _steps.csv (psd generate reacher); the headline (targets=symmetric) reads
// data_dir/paper_like, targets=same-side-shared-p data_dir/shared_p.
// reacher_experiment: the experiment's description under options.readings,
// its demonstrations read (for compute_policy_experiment); run_reacher runs it.
PolicyExperiment reacher_experiment(const PolicyExperimentOptions& options);
PolicyExperimentReport run_reacher(const PolicyExperimentOptions& options);

// The Reacher for keyword options (the registry entry's make): {} is the
// same-side layout (env::ReacherSpec's targets), {"layout": theta} the targets
// at +-theta degrees (env::symmetric_reacher_layout, 0 < theta < 180).
// InvalidArgument naming an unknown key or a bad value. One object per
// options, for the program's life.
const env::Reacher& reacher_environment(const nlohmann::json& options = nlohmann::json::object());
// The Reacher's registry entry (registry.hpp): the environment (keyword
// options as above) and this experiment, which needs the shipped demonstrations.
EnvironmentEntry reacher_entry();

}  // namespace psd::experiments
