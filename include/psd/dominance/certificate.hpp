#pragma once
// Theorem 3.8 as a certificate: PSD over the demonstrator *population* from
// N IID demonstrations. Builds the shifted distribution P^{N+} of eq. (37)
// (the empirical CMF lowered by epsilon everywhere, epsilon put at the
// unreachable best value; its mass function on the grid of the
// demonstrations' feature coordinates), sets the unrealizable
// mass apart as Appendix B describes, and decides whether the imitator's
// matched subdominance (alpha = 1, beta = 0) against the rest is zero.
// docs/math.md states the reading of Appendix B and works a 1-D example.
#include <optional>
#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"

namespace psd::dominance {

// P^{N+} of eq. (37) for the demonstrations' empirical distribution.
struct ShiftedDistribution {
  // support points with positive mass that some demonstration is no worse
  // than (Pareto-dominates or equals), in the demos' feature convention
  Matrix points;
  Vector mass;                   // their masses (they sum to 1 - unrealizable_mass)
  // the other support points on the grid (no demonstration reaches them) and their masses
  Matrix unreachable_points;
  Vector unreachable_mass;
  double unrealizable_mass = 0;  // u: unreachable_mass's sum plus the mass at the unreachable best value (epsilon + extra_shift)
  // mass moved to the unreachable best value beyond epsilon: 0 for K <= 2;
  // for K >= 3 [F^N - epsilon]_+ need not be a CMF, and the distribution
  // built is a maximal CMF below it, found greedily, which may lie lower
  double extra_shift = 0;
  long grid_points = 0;          // size of the grid: the product over features of their distinct values
};

// epsilon in (0, 1]; demos' weights are the empirical probabilities (the
// theorem assumes N IID draws, i.e. uniform weights). The mass function is
// that of a CMF G <= [F^N - epsilon]_+ at every point of R^K (so G <= F
// wherever eq. (36) holds): the greedy, lexicographic one that no mass can be
// raised in. For K <= 2 G equals [F^N - epsilon]_+, whose finite differences
// are then non-negative; docs/math.md shows why K >= 3 needs more. The grid
// has prod_k (distinct values of feature k) points: O(K^2 grid + support N K)
// time, about one grid of doubles in memory.
// Throws InvalidArgument when the grid exceeds max_grid_points.
ShiftedDistribution shifted_distribution(const SampleSet& demos, double epsilon, Sense sense,
                                         long max_grid_points = 20'000'000);

// A matched value at or below this counts as zero: the exact solver's masses
// and costs carry rounding of this order, never a real gap (Theorem 3.6 and
// 3.8 read "== 0" in exact arithmetic).
inline constexpr double kCertifiedMatchedValue = 1e-12;

struct GeneralizationCertificate {
  double epsilon = 0;
  double confidence = 0;     // 1 - N K exp(-2 N epsilon^2), clamped to [0, 1]
  int n_demos = 0, k = 0;
  Sense sense = Sense::kCost;
  bool certified = false;    // matched_value <= kCertifiedMatchedValue: PSD over the population with probability >= confidence
  double matched_value = 0;  // max over the worst-case point of OT_{subdom_{1,0}}(imitator, realizable + u delta)
  double unrealizable_mass = 0;
  double extra_shift = 0;    // ShiftedDistribution::extra_shift (counted in unrealizable_mass)
  int support_points = 0;    // realizable support points of P^{N+}
  int worst_case_demo = -1;  // demonstration (row) where u is placed in the maximising case; -1 when u = 0
  long grid_points = 0;
};

// Decides Theorem 3.8's premise for an imitator sample set. The unrealizable
// mass u is matched to a realizable demonstration xi_wc chosen adversarially
// (Appendix B): the imitator must beat realizable + u delta_{xi_wc} for every
// Pareto-maximal demonstration xi_wc. One exact OT per such demonstration.
// The epsilon of a certificate from exactly one of epsilon (in (0, 1]) and
// confidence (in (0, 1): the smallest epsilon reaching it), as `psd certify`
// and psd.certify take them. InvalidArgument for neither or both, a value out
// of range, or a confidence that needs epsilon > 1 ("more demonstrations are
// needed").
double certificate_epsilon(long n, long k, std::optional<double> epsilon, std::optional<double> confidence);

GeneralizationCertificate certify_generalization(const SampleSet& imitator, const SampleSet& demos, double epsilon,
                                                 Sense sense);

}  // namespace psd::dominance
