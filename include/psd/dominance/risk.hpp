#pragma once
// Risk measures of Appendix A.1 / Theorem 2.5, exact for weighted discrete
// samples of a reward X (higher is better).
#include <vector>

#include "psd/core/types.hpp"

namespace psd::dominance {

struct RiskProfile {
  double mean = 0;
  std::vector<double> var;   // VaR_c = inf{x : P(X <= x) >= c}, one per level c
  std::vector<double> cvar;  // CVaR_c = (1/c) int_0^c VaR_g dg, one per level
  std::vector<double> rvar;  // RVaR_{c,d} = (1/(d-c)) int_c^d VaR_g dg, consecutive level pairs
};

// values: N finite rewards, weights: N finite values >= 0 with a positive sum
// (normalised inside; zero-weight samples carry no probability), levels:
// strictly increasing in (0, 1]; anything else is InvalidArgument. For VaR,
// cumulative probabilities within 1e-12 of a level count as reaching it; the
// CVaR / RVaR integrals are exact. O(N log N + L).
RiskProfile risk_profile(const Vector& values, const Vector& weights, const std::vector<double>& levels);

// Throws InvalidArgument unless levels are strictly increasing in (0, 1].
void validate_levels(const std::vector<double>& levels);

}  // namespace psd::dominance
