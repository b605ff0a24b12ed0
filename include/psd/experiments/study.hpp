#pragma once
// `psd study table2`: Table 2 under the headline reading, under each reading
// of docs/readings.md changed alone and under the all-literal combination,
// over several seeds, with the claims of table2_claims judged for each. The
// learners of every reading share one cache of finished units, so a learner
// that a reading does not touch (the baselines under a PSD reading, every
// learner under an evaluation-only reading) is trained once.
#include <functional>
#include <string>
#include <vector>

#include "psd/experiments/policy_experiment.hpp"
#include "psd/experiments/readings.hpp"

namespace psd::experiments {

struct StudyReading {
  std::string name;  // "headline", "episode=fixed-horizon", ..., "all-literal"
  Readings readings;
};

// The study's rows for an experiment: the headline, each value of each of its
// switches alone, and the all-literal combination.
std::vector<StudyReading> study_readings(ReadingScope scope);

using ExperimentRunner = std::function<PolicyExperimentReport(const PolicyExperimentOptions&)>;

struct StudyOptions {
  // the experiment's options (its defaults, seeds, budgets, jobs, progress);
  // out_dir is the study's folder, each reading's run goes to out_dir/<reading>/
  PolicyExperimentOptions experiment;
  ReadingScope scope = ReadingScope::kPointBot;
  std::string title;                // "Point Bot"
  std::vector<std::string> only;    // the study readings to run, by name (empty: all)
  void validate() const;            // InvalidArgument naming the unknown reading
};

struct StudyRow {
  StudyReading reading;
  PolicyExperimentReport report;
};

struct StudyReport {
  std::vector<StudyRow> rows;
  std::vector<std::string> files;
  std::string markdown;
  double seconds = 0;
};

// Runs `run` once per study reading (extras only for the headline; one
// cache folder, out_dir/cache) and writes study.csv (one row per reading and
// method: the Table 2 cells, mean and sd), study_claims.csv (reading, claim,
// holds on the mean, seeds on which it holds), study.md and the figure
// study_claims.png/.svg (claims x readings).
StudyReport run_study(const StudyOptions& options, const ExperimentRunner& run);

}  // namespace psd::experiments
