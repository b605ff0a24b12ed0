#pragma once
// Internal: the evaluation rows, tables and training logs shared by the
// policy-model experiments (Point Bot, Reacher).
#include <functional>
#include <string>
#include <vector>

#include "psd/algo/common/rollout.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/core/sample_set.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/experiments/pointbot.hpp"

namespace psd::experiments {

// One paper row of Table 2 (Pareto min, avg, max; stochastic), typed in for comparison.
struct PaperRow {
  const char* method;
  double min, avg, max, stochastic;
};

// Pareto and stochastic dominance of samples against demos; `extra` is the
// environment-specific column (obstacle-free share, red-target share, ...).
PolicyRow evaluate_samples(const std::string& method, const SampleSet& samples, const SampleSet& demos,
                           const Matrix& thetas, double extra, const std::vector<PaperRow>& paper);

// The evaluation rollouts of the learners of Table 2.
struct LearnerRollouts {
  std::vector<algo::Trajectory> bc, gail, rail, infogail, psd, psd_alpha, subdominance;
};

// Table 2's rows in the paper's order (Demonstrations, Behavior Cloning,
// GAIL, RAIL, InfoGAIL*, PSD, PSD-alpha*), then subdominance minimisation.
// The demonstrations' Pareto columns leave each one out (how often another
// demonstration dominates it); share(trajectories) fills PolicyRow::mode_share.
std::vector<PolicyRow> table2_rows(const env::Environment& env, const std::vector<algo::Trajectory>& demos,
                                   const LearnerRollouts& rollouts, const Matrix& thetas,
                                   const std::function<double(const std::vector<algo::Trajectory>&)>& share,
                                   const std::vector<PaperRow>& paper);

// Pareto dominance of each demonstration by the other demonstrations.
dominance::ParetoDominance leave_one_out_pareto(const SampleSet& demos);

// progress_<learner>.csv: one row per iteration, feature columns named after the env's features.
std::string progress_csv(const std::vector<algo::IterationLog>& log, const std::vector<std::string>& feature_names);

std::string table_markdown(const std::vector<PolicyRow>& rows, const std::string& extra_column);
std::string table_csv(const std::vector<PolicyRow>& rows, const std::string& extra_column);

}  // namespace psd::experiments
