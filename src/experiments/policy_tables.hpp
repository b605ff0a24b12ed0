#pragma once
// Internal: the evaluation rows, tables and training logs shared by the
// policy-model experiments (Point Bot, Reacher).
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/core/sample_set.hpp"
#include "psd/env/trajectory.hpp"
#include "psd/experiments/policy_experiment.hpp"

namespace psd::experiments {

// Pareto and stochastic dominance of samples against the evaluation
// demonstrations (cost sense); `share` fills PolicyStats::mode_share.
// relative_tolerance: Pareto dominance within that fraction of each
// feature's range over `demos` (the tolerance reading; 0: exact).
PolicyRow evaluate_samples(const std::string& method, const SampleSet& samples, const SampleSet& demos,
                           const Matrix& thetas, double share, const std::vector<PaperRow>& paper, double relative_tolerance = 0);

// relative x (max_k - min_k) of each feature over `set`; empty for 0 (exact comparisons).
Vector range_tolerance(const SampleSet& set, double relative);

// Table 2's rows: the Demonstrations row, then one per learner, in the
// order given (each learner's name and evaluation rollouts).
// Scoring::kWithheld: every learner against the withheld demonstrations,
// the Demonstrations row the training set against them (Table 1's protocol).
// Scoring::kTrainingLeaveOneOut: every learner against the training
// demonstrations; the Demonstrations row's Pareto dominance of demonstration
// j by the other training demonstrations (never j itself), its stochastic
// rates those of the set against itself (weak 1, strict 0).
// DemoRow::kLeaveOneOut: the Demonstrations row's Pareto dominance is the
// leave-one-out one above whatever the scoring (the learners' rows unchanged).
// EvaluationOptions::pareto_tolerance: every Pareto comparison within that
// fraction of each feature's range over the demonstrations compared with.
std::vector<PolicyRow> table2_rows(const env::Environment& env, const Demonstrations& training,
                                   const Demonstrations& withheld,
                                   const std::vector<std::pair<std::string, const std::vector<env::Trajectory>*>>& learners,
                                   const Matrix& thetas, const std::function<double(const std::vector<env::Trajectory>&)>& share,
                                   const std::vector<PaperRow>& paper, const EvaluationOptions& evaluation = {});


// Row-wise mean and standard deviation over seeds, with the median, the
// interquartile mean and the extremes (the tables must list the same
// methods in the same order).
std::vector<PolicyRow> mean_over_seeds(const std::vector<std::vector<PolicyRow>>& per_seed);

using algo::progress_csv;  // progress_<learner>.csv of the PSD runs

// "0.123" for one seed, "0.123 ± 0.045" (mean ± sd) for several.
std::string mean_sd_cell(double mean, double sd, int seeds, int digits = 3);

// A cell is bimodal when its seeds reach both ends of [0, 1] (every
// PolicyStats number is a rate or a share): some at most kBimodalLow and
// some at least kBimodalHigh (docs/statistics.md). The mean of such a cell
// describes no seed, so its table cell adds the median and the IQM.
inline constexpr double kBimodalLow = 0.1, kBimodalHigh = 0.9;
bool bimodal(const PolicyRow& row, double PolicyStats::*field);
// mean_sd_cell of row's field, then " (median m, IQM q)" when bimodal.
std::string seeds_cell(const PolicyRow& row, double PolicyStats::*field, int digits = 3);

// share_column / share_label: the name of PolicyStats::mode_share in CSV and Markdown.
std::string table_markdown(const std::vector<PolicyRow>& rows, const std::vector<std::string>& feature_names,
                           const std::string& share_label);
// reading: the Readings::label of the run, written in a `reading` column
std::string table_csv(const std::vector<PolicyRow>& rows, const std::vector<std::string>& feature_names,
                      const std::string& share_column, const std::string& reading);

}  // namespace psd::experiments
