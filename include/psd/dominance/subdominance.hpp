#pragma once
// Subdominance, eq. (7). Eq. (8), the matching on it, is dominance::match (match.hpp).
#include <vector>

#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"

namespace psd::dominance {

// subdom_{alpha,beta}(xi, demo) = sum_k [alpha_k (f_k(demo) - f_k(xi)) + beta]_+  (reward sense, eq. 7)
//                               = sum_k [alpha_k (f_k(xi) - f_k(demo)) + beta]_+  (cost sense).
// How far xi is from Pareto-dominating the demonstration by margin beta.
// imitator, demo: K features; alpha: K entries > 0; beta >= 0.
double subdominance(const Eigen::Ref<const Vector>& imitator, const Eigen::Ref<const Vector>& demo, const Vector& alpha,
                    double beta, Sense sense);

// The N x M matrix subdom(imitator_i, demo_j). O(N M K).
Matrix subdominance_matrix(const SampleSet& imitator, const SampleSet& demos, const Vector& alpha, double beta,
                           Sense sense);

// Throws InvalidArgument unless alpha has K entries, all finite and > 0, and beta >= 0.
void validate_alpha_beta(const Vector& alpha, double beta, int num_features);

}  // namespace psd::dominance
