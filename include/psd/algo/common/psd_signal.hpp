#pragma once
// The per-rollout improvement signals of Algorithm 1, from a matching gamma
// (n rollouts x m demonstrations) and the subdominance matrix C.
#include <string>
#include <string_view>

#include "psd/core/sample_set.hpp"
#include "psd/dominance/match.hpp"

namespace psd::algo {

enum class PsdSignal {
  kDemoNormalization,  // eq. (10)
  kWeightedBestMatch,  // eq. (11)
  // Subdominance minimisation (Ziebart et al. 2022; the paper's Figure 11):
  // no transport matching, every rollout against every demonstration. The
  // trainer uses the independent coupling gamma = a b^T, with which eq. (10)
  // gives a_i = (1/n) (sum_j b_j C_ij - mean_i' sum_j b_j C_i'j).
  kAverageSubdominance,
  // eq. (10) as printed: a_i = sum_j gamma_ij (C_ij - sum_i' gamma_i'j C_i'j),
  // the matched sum subtracted instead of the mean (docs/readings.md,
  // eq10-baseline=sum); these signals do not sum to zero.
  kDemoNormalizationSum,
};
std::string to_string(PsdSignal s);
// "demo-normalization" | "weighted-best-match" | "average-subdominance" | "demo-normalization-sum"
PsdSignal parse_psd_signal(std::string_view text);

// eq. (10): a_i = sum_j gamma_ij (C_ij - cbar_j), cbar_j = sum_i' gamma_i'j C_i'j / sum_i' gamma_i'j
// (the gamma-weighted mean cost of demonstration j; docs/pointbot.md explains
// the normalisation). eq. (11): a_i = sum_j (gamma_ij C_ij - [i = argmin_i' C_i'j] sum_i' gamma_i'j C_i'j).
// Both sum to zero over i (kDemoNormalizationSum, the printed eq. (10), does
// not). Larger a_i = worse rollout.
Vector psd_signal(const Matrix& gamma, const Matrix& cost, PsdSignal signal);

// Lines 4-6 of Algorithm 1 for one batch: the subdominance cost (eq. 7),
// the matching (eq. 8, quadratically regularised as the paper's MOSEK
// lambda; the independent coupling for kAverageSubdominance) and the signal.
struct PsdStepOptions {
  Vector alpha;          // K weights > 0 of eq. (7) as applied (the trainer passes alpha * feature scale); empty: ones
  double margin = 1e-3;  // beta >= 0 of eq. (7) (C.2: 0.001)
  double lambda = 1e-3;  // quadratic regularisation > 0 of the matching (C.2: 0.001)
  PsdSignal signal = PsdSignal::kDemoNormalization;
  void validate(int num_features) const;
};

struct PsdStep {
  Matrix cost;                    // N x M subdominance of rollout i against demonstration j (cost sense)
  dominance::MatchResult match;   // dominance::match's: dense plan gamma (N x M), value <gamma, C>, objective value + lambda ||gamma||^2 (its cost moved to `cost`)
  Vector signal;                  // N per-rollout signals a_i of eq. (10) / (11); they sum to zero
};

// rollouts and demos: cost-sense features with the same names; their weights
// are the matching's marginals. O(N M K) for the cost (dominance::match's,
// reused for the signal) plus one quadratic OT.
PsdStep psd_step(const SampleSet& rollouts, const SampleSet& demos, const PsdStepOptions& options);

// Euclidean projection onto {sum alpha = 1, alpha_k >= floor}.
Vector project_alpha(const Vector& alpha, double floor);

}  // namespace psd::algo
