#pragma once
// Subdominance, eq. (7), and matched subdominance minimisation, eq. (8).
#include <vector>

#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"
#include "psd/ot/exact.hpp"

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

struct MatchedSubdominance {
  double value = 0;           // OT_{subdom_{alpha,beta}}(P_imitator, P_demos), eq. (8)
  ot::TransportResult match;  // the optimal coupling (N x M) and its duals
};

// Eq. (8) solved exactly. Zero certifies pluralistic stochastic dominance
// (Theorem 3.6) for any alpha > 0, beta >= 0.
MatchedSubdominance matched_subdominance(const SampleSet& imitator, const SampleSet& demos, const Vector& alpha,
                                         double beta, Sense sense, const ot::ExactOptions& options = {});

// A transport plan as its non-zero entries (row, column, mass); a basic
// optimal solution has at most N + M - 1 of them.
struct SparsePlan {
  std::vector<int> rows, cols;
  std::vector<double> mass;
};

struct SparseMatchedSubdominance {
  double value = 0;   // eq. (8), the same number matched_subdominance gives
  SparsePlan plan;    // entries in increasing (row, column) order
  Vector row_dual;    // f (imitator) and g (demonstrations) with f_i + g_j <= C_ij, a.f + b.g = value;
  Vector col_dual;    // rows and columns of zero weight get the largest value keeping f_i + g_j <= C_ij, as in solve_exact
  double marginal_error = 0;  // max |plan marginal - given marginal| (rounding of the masses)
  ot::Status status = ot::Status::kOptimal;
  long iterations = 0;  // network simplex pivots
  double seconds = 0;
};

// Eq. (8) solved exactly without storing the N x M cost or plan: the network
// simplex prices arcs from the features (eq. 7 evaluated on the fly, bit for
// bit as subdominance_matrix). Memory O((N + M) K); about K times the
// arithmetic of the dense solve per priced arc. For N = M = 10,000 the dense
// path would need 1.6 GB for the cost and the plan alone.
SparseMatchedSubdominance matched_subdominance_sparse(const SampleSet& imitator, const SampleSet& demos,
                                                      const Vector& alpha, double beta, Sense sense,
                                                      const ot::ExactOptions& options = {});

}  // namespace psd::dominance
