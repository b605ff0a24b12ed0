#pragma once
// The full evaluation behind `psd evaluate`: Pareto dominance, stochastic
// dominance rate, matched subdominance (eq. 8), the PSS bracket (Def. 3.2)
// and, per explicit weight, the risk measures of Theorem 2.5.
#include <cstdint>
#include <optional>
#include <vector>

#include "psd/dominance/pareto.hpp"
#include "psd/dominance/pss.hpp"
#include "psd/dominance/risk.hpp"
#include "psd/dominance/stochastic.hpp"

namespace psd::dominance {

struct EvaluateOptions {
  Sense sense = Sense::kCost;
  Vector alpha;                // K entries > 0 for eq. (8); empty = all ones
  double margin = 0;           // beta of eq. (8), >= 0
  std::optional<Matrix> weights;  // explicit theta rows (T x K); when set, per-weight details are reported
  int random_weights = 1000;   // otherwise: this many Dirichlet(1,...,1) weights
  std::uint64_t seed = 0;      // seed of the random weights
  std::vector<double> levels{0.1, 0.25, 0.5, 0.75, 0.9};  // VaR / CVaR levels, increasing in (0, 1]
  PssOptions pss;
  int jobs = 0;  // threads for the dominance rate; 0: this process's share of the cores (resolve_jobs)
  void validate(int num_features) const;
};

struct WeightReport {
  Vector theta;
  StochasticDominance dominance;
  RiskProfile imitator, demos;  // of the reward r = theta.f (reward sense) or -theta.f (cost sense)
};

struct EvaluationReport {
  int n_demos = 0, n_imitator = 0;
  std::vector<std::string> features;
  Sense sense = Sense::kCost;
  ParetoDominance pareto;
  DominanceRate stochastic;
  Vector alpha;
  double margin = 0;
  double matched_subdominance = 0;
  PssResult pss;
  std::vector<WeightReport> per_weight;  // only with explicit weights
  std::vector<double> levels;
};

// Both sets must have the same feature names in the same order.
EvaluationReport evaluate(const SampleSet& imitator, const SampleSet& demos, const EvaluateOptions& options);

}  // namespace psd::dominance
