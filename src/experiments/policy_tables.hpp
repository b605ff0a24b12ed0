#pragma once
// Internal: the evaluation rows, tables and training logs shared by the
// policy-model experiments (Point Bot, Reacher).
#include <functional>
#include <string>
#include <vector>

#include "psd/env/trajectory.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/core/sample_set.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/experiments/policy_experiment.hpp"

namespace psd::experiments {

// Pareto and stochastic dominance of samples against demos; `extra` is the
// environment-specific column (obstacle-free share, red-target share, ...).
PolicyRow evaluate_samples(const std::string& method, const SampleSet& samples, const SampleSet& demos,
                           const Matrix& thetas, double extra, const std::vector<PaperRow>& paper);

// Table 2's rows in the paper's order (Demonstrations, Behavior Cloning,
// GAIL, RAIL, InfoGAIL*, PSD, PSD-alpha*), then subdominance minimisation.
// The demonstrations' Pareto columns leave each one out (how often another
// demonstration dominates it); share(trajectories) fills PolicyRow::mode_share.
std::vector<PolicyRow> table2_rows(const env::Environment& env, const std::vector<env::Trajectory>& demos,
                                   const PolicyExperimentRollouts& rollouts, const Matrix& thetas,
                                   const std::function<double(const std::vector<env::Trajectory>&)>& share,
                                   const std::vector<PaperRow>& paper);

// Pareto dominance of each demonstration by the other demonstrations.
dominance::ParetoDominance leave_one_out_pareto(const SampleSet& demos);

// progress_<learner>.csv: one row per iteration, feature columns named after the env's features.
std::string progress_csv(const std::vector<algo::IterationLog>& log, const std::vector<std::string>& feature_names);

std::string table_markdown(const std::vector<PolicyRow>& rows, const std::string& extra_column);
std::string table_csv(const std::vector<PolicyRow>& rows, const std::string& extra_column);

}  // namespace psd::experiments
