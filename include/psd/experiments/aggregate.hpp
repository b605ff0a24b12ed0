#pragma once
// psd aggregate: per-seed result tables turned into estimates with
// intervals (psd::stats): each learner's mean, median and interquartile mean
// per metric with 95 % percentile-bootstrap intervals, the paired differences
// against a reference learner with their interval and the probability of
// improvement, as a tidy CSV, Markdown and an interval figure.
#include <cstdint>
#include <string>
#include <vector>

namespace psd::experiments {

struct AggregateOptions {
  // table2_<env>_seed_<S>.csv files (the seed from the name, or a `seed`
  // column), or any CSV with a `seed` column, a `method` column (or
  // `learner`) and numeric metric columns; several files pool their rows
  std::vector<std::string> inputs;
  std::vector<std::string> metrics;  // the metric columns to aggregate; empty: every numeric column but seed and *_sd
  // the learner the paired differences are taken against; empty: none;
  // "auto": PSD when the inputs have it, else none
  std::string reference = "auto";
  double confidence = 0.95;
  int n_resamples = 10000;
  std::uint64_t seed = 0;            // of the bootstrap (each cell's stream derived from it and the cell's names)
  std::string out_dir;               // aggregate.csv, aggregate.md, aggregate.png/.svg; empty: nothing written
  void validate() const;             // InvalidArgument naming the option
};

struct AggregateCell {
  std::string method, metric;
  int seeds = 0;
  double mean = 0, mean_low = 0, mean_high = 0;
  double median = 0;
  double iqm = 0, iqm_low = 0, iqm_high = 0;
  // against the reference learner, seed by seed (NaN for the reference itself or without a reference)
  double difference = 0, difference_low = 0, difference_high = 0;
  double probability_of_improvement = 0;  // P(this learner > the reference) over seeds
};

struct AggregateReport {
  std::vector<AggregateCell> cells;  // method (input order) x metric (column order)
  std::vector<std::string> methods, metrics;
  std::vector<std::uint64_t> seeds;  // the seeds found
  std::string csv, markdown;
  std::vector<std::string> files;    // written
};

// Reads the inputs, computes every cell, writes the outputs when out_dir is
// set. InputError naming the file and line for a malformed table, a seed
// missing for some learner, or a metric absent; InvalidArgument for bad options.
AggregateReport aggregate(const AggregateOptions& options);

}  // namespace psd::experiments
