#pragma once
// The matched minimal subdominance imitator of Definition 3.7 / eq. (9): a
// distribution over candidate trajectories learned by one-sided transport
// from the demonstrations.
#include <vector>

#include "psd/core/sample_set.hpp"
#include "psd/core/sense.hpp"
#include "psd/ot/one_sided.hpp"

namespace psd::algo {

struct FullyRealizableOptions {
  Vector alpha;          // K subdominance weights > 0 (empty: all ones), eq. (7)
  double margin = 0.5;   // beta >= 0 of eq. (7); Sec. 4.2 uses 0.5
  double lambda = 1e-3;  // regularisation weight of eq. (9); Sec. 4.2 / C.2 use 0.001
  ot::OneSidedRegularizer regularizer = ot::OneSidedRegularizer::kImitatorMarginal;  // ||P_pi||^2 or ||gamma||^2
  bool prune = true;     // drop candidates Pareto-dominated by another candidate first (Sec. 4.2)
  long max_iterations = 200000;  // of the one-sided solver
  double tolerance = 1e-10;      // its certified relative optimality gap
  void validate(int num_features) const;
};

struct FullyRealizableResult {
  SampleSet imitator;        // the kept candidates with the learned probabilities P_pi (eq. 9 marginal)
  std::vector<int> kept;     // rows of the candidate set kept after pruning, in imitator order
  Matrix plan;               // gamma: kept candidates x demonstrations
  double objective = 0;      // eq. (9) objective at the solution
  double optimality_gap = 0; // certified bound on objective - optimum
  bool converged = false;
};

// Fits eq. (9) against `demos` (their probabilities are the fixed marginal).
// Candidates and demos must have the same feature names.
FullyRealizableResult fit_fully_realizable(const SampleSet& candidates, const SampleSet& demos, Sense sense,
                                           const FullyRealizableOptions& options = {});

}  // namespace psd::algo
