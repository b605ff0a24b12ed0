#pragma once
// CSV files of trajectory sample sets.
// Format: a header row; a column named `weight` holds probabilities
// (non-negative, normalised on load; uniform when absent); columns named `id`
// or `label` are strings carried through; every other column is a numeric
// feature. Fields are separated by commas and may be double-quoted.
// Errors are psd::InputError "FILE:LINE:COLUMN: message" (1-based).
#include <string>
#include <vector>

#include "psd/core/sample_set.hpp"

namespace psd::io {

SampleSet read_sample_set_csv(const std::string& path);
// The same for CSV text already in memory; `name` takes the file's place in
// error messages.
SampleSet parse_sample_set_csv(const std::string& content, const std::string& name);

// A demonstration set and an imitator set over the same features, the
// imitator's columns in the demonstrations' order.
struct SamplePair {
  SampleSet demos;
  SampleSet imitator;
};
// "" when the two sets name the same features (in any order); otherwise the
// message "feature columns [a,b] differ from DEMOS_SOURCE's [a,c]" (the
// imitator's names first), which both front ends report.
std::string feature_mismatch(const SampleSet& imitator, const SampleSet& demos, const std::string& demos_source);
// Both files read (read_sample_set_csv) and the imitator's features put in
// the demonstrations' order: what psd evaluate / match and psd.evaluate /
// psd.match do with two paths. A feature_mismatch is InputError
// "IMITATOR_PATH:1:0: <the message>".
SamplePair read_sample_pair(const std::string& demos_path, const std::string& imitator_path);

// Rows of reward weights theta (T x K) from a CSV whose header names the same
// features as `names` (any order). Every entry must be finite and >= 0.
Matrix read_weights_csv(const std::string& path, const std::vector<std::string>& names);

// Writes `set` with its ids/labels, features and a `weight` column, through
// write_file_atomic().
void write_sample_set_csv(const std::string& path, const SampleSet& set);

// Shortest text that reads back as the same double ("%.17g" trimmed).
std::string format_double(double value);

}  // namespace psd::io
