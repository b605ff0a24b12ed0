#pragma once
// Internal: the evaluation rows, tables and training logs shared by the
// policy-model experiments (Point Bot, Reacher).
#include <functional>
#include <string>
#include <vector>

#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/core/sample_set.hpp"
#include "psd/env/trajectory.hpp"
#include "psd/experiments/policy_experiment.hpp"

namespace psd::experiments {

// Pareto and stochastic dominance of samples against the evaluation
// demonstrations (cost sense); `share` fills PolicyStats::mode_share.
PolicyRow evaluate_samples(const std::string& method, const SampleSet& samples, const SampleSet& demos,
                           const Matrix& thetas, double share, const std::vector<PaperRow>& paper);

// Table 2's rows in the paper's order (Demonstrations, Behavior Cloning,
// GAIL, RAIL, InfoGAIL*, PSD, PSD-alpha*), then subdominance minimisation and
// the descent-alpha ablation, all scored against the withheld demonstrations.
// The Demonstrations row is the training set scored against them (Table 1's
// protocol).
std::vector<PolicyRow> table2_rows(const env::Environment& env, const Demonstrations& training,
                                   const Demonstrations& withheld, const PolicyExperimentRollouts& rollouts,
                                   const Matrix& thetas, const std::function<double(const std::vector<env::Trajectory>&)>& share,
                                   const std::vector<PaperRow>& paper);

// Row-wise mean and standard deviation over seeds (the tables must list the
// same methods in the same order).
std::vector<PolicyRow> mean_over_seeds(const std::vector<std::vector<PolicyRow>>& per_seed);

using algo::progress_csv;  // progress_<learner>.csv of the PSD runs

// share_column / share_label: the name of PolicyStats::mode_share in CSV and Markdown.
std::string table_markdown(const std::vector<PolicyRow>& rows, const std::vector<std::string>& feature_names,
                           const std::string& share_label);
std::string table_csv(const std::vector<PolicyRow>& rows, const std::vector<std::string>& feature_names,
                      const std::string& share_column);

}  // namespace psd::experiments
