#pragma once
// Statistics of demonstration sets alone, computed before any learner runs:
// the Demonstrations row of Table 2 (a training set scored against a
// withheld one) and how the quality of a mode's demonstrations varies. The
// Reacher generator is calibrated on them (docs/reacher.md).
#include <string>
#include <vector>

#include "psd/core/sample_set.hpp"

namespace psd::experiments {

// Per feature, the (weighted, population) standard deviation of the set. O(N K).
Vector feature_standard_deviation(const SampleSet& set);

struct DemonstrationStatistics {
  // Pareto dominance of each withheld demonstration by the training set
  // (cost sense): the share of training mass that is <= it in every feature.
  double pareto_min = 0, pareto_avg = 0, pareto_max = 0;
  // Per mode (label) of the training set, in order of first appearance:
  std::vector<std::string> modes;
  std::vector<double> correlation;   // mean pairwise Pearson correlation of the features within the mode
  std::vector<double> undominated;   // share of the mode's demonstrations no other of the mode Pareto-dominates
};

// training, withheld: cost-sense features with the same names; labels: the
// training set's mode per row. O(N M K + N^2 K).
DemonstrationStatistics demonstration_statistics(const SampleSet& training, const std::vector<std::string>& labels,
                                                 const SampleSet& withheld);

}  // namespace psd::experiments
