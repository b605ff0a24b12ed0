#pragma once
// BROIL (Brown, Niekum & Petrik 2020), the baseline-regret ("Regret") form:
//   max_x  lambda E_i[ R_i . mu(x) ] + (1 - lambda) CVaR_alpha( R_i . mu(x) - R_i . mu_E )
// over posterior reward samples R_i = -theta_i (cost weights from Bayesian
// IRL), as one linear program over occupancy measures.
#include "psd/algo/bayesian_irl.hpp"
#include "psd/algo/common/grid_policy.hpp"

namespace psd::algo {

struct BroilOptions {
  double lambda = 0.5;  // weight of the expected return; 1 - lambda on the CVaR term
  double alpha = 0.95;  // CVaR level: the mean of the worst 1 - alpha of the posterior (BROIL's default)
  void validate() const;
};

struct BroilResult {
  GridPolicy policy;
  TrajectoryDistribution imitator;
  double objective = 0;
  bool optimal = false;
};

// posterior: rows of cost weights theta_i (equally likely); demos: the
// demonstrations whose feature expectation mu_E is the regret baseline.
BroilResult fit_broil(const env::GridWorld& world, const Matrix& posterior, const SampleSet& demos,
                      const BroilOptions& options = {});

}  // namespace psd::algo
