#pragma once
// The per-rollout improvement signals of Algorithm 1, from a matching gamma
// (n rollouts x m demonstrations) and the subdominance matrix C.
#include <string>
#include <string_view>

#include "psd/core/types.hpp"

namespace psd::algo {

enum class PsdSignal {
  kDemoNormalization,  // eq. (10)
  kWeightedBestMatch,  // eq. (11)
  // Subdominance minimisation (Ziebart et al. 2022; the paper's Figure 11):
  // no transport matching, every rollout against every demonstration. The
  // trainer uses the independent coupling gamma = a b^T, with which eq. (10)
  // gives a_i = (1/n) (sum_j b_j C_ij - mean_i' sum_j b_j C_i'j).
  kAverageSubdominance,
};
std::string to_string(PsdSignal s);
PsdSignal parse_psd_signal(std::string_view text);  // "demo-normalization" | "weighted-best-match" | "average-subdominance"

// eq. (10): a_i = sum_j gamma_ij (C_ij - cbar_j), cbar_j = sum_i' gamma_i'j C_i'j / sum_i' gamma_i'j
// (the gamma-weighted mean cost of demonstration j; docs/pointbot.md explains
// the normalisation). eq. (11): a_i = sum_j (gamma_ij C_ij - [i = argmin_i' C_i'j] sum_i' gamma_i'j C_i'j).
// Both sum to zero over i. Larger a_i = worse rollout.
Vector psd_signal(const Matrix& gamma, const Matrix& cost, PsdSignal signal);

// Gradient of sum_ij gamma_ij sum_k [scale_k alpha_k d_ijk + beta]_+ with respect to alpha, where
// d_ijk = f_k(rollout_i) - f_k(demo_j) (cost sense), gamma held fixed.
Vector alpha_gradient(const Matrix& gamma, const Matrix& rollout_features, const Matrix& demo_features,
                      const Vector& alpha, const Vector& scale, double beta);

// Euclidean projection onto {sum alpha = 1, alpha_k >= floor}.
Vector project_alpha(const Vector& alpha, double floor);

}  // namespace psd::algo
