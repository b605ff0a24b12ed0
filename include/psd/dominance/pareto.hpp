#pragma once
// Pareto dominance frequencies of Section 4.1.
#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"

namespace psd::dominance {

struct ParetoDominance {
  Vector per_demo;  // M values: P_{xi ~ imitator}(f(xi) no worse than f(demo_j) in every feature)
  double min = 0;   // min over demonstrations
  double avg = 0;   // average weighted by the demonstrations' probabilities
  double max = 0;   // max over demonstrations
};

// "No worse" is <= for costs and >= for rewards; the comparisons are exact
// unless `tolerance` (K entries >= 0, in the features' units) lets a sample
// be worse by up to tolerance_k in feature k. O(N M K). InvalidArgument for a
// tolerance of another size or with a negative entry.
ParetoDominance pareto_dominance(const SampleSet& imitator, const SampleSet& demos, Sense sense,
                                 const Vector& tolerance = Vector());

// Leave-one-out: P(another row of `set` no worse than row j), the other rows'
// weights renormalised, for every row j; a row is never compared with
// itself. Needs at least two rows. O(N^2 K). `tolerance` as above.
ParetoDominance leave_one_out_pareto_dominance(const SampleSet& set, Sense sense, const Vector& tolerance = Vector());

// Indices of the rows of `set` not Pareto-dominated by another row (a row
// dominates another if it is no worse everywhere and better somewhere;
// identical rows keep the first). O(N^2 K).
std::vector<int> pareto_front(const SampleSet& set, Sense sense);

}  // namespace psd::dominance
