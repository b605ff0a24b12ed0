#include "psd/dominance/risk.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "psd/core/error.hpp"
#include "psd/dominance/stochastic.hpp"

namespace psd::dominance {

void validate_levels(const std::vector<double>& levels) {
  if (levels.empty()) throw InvalidArgument("levels must not be empty");
  for (std::size_t i = 0; i < levels.size(); ++i) {
    if (!(levels[i] > 0) || !(levels[i] <= 1))
      throw InvalidArgument("level " + std::to_string(levels[i]) + " must be in (0, 1]");
    if (i > 0 && !(levels[i] > levels[i - 1])) throw InvalidArgument("levels must be strictly increasing");
  }
}

RiskProfile risk_profile(const Vector& values, const Vector& weights, const std::vector<double>& levels) {
  validate_levels(levels);
  if (values.size() != weights.size() || values.size() == 0)
    throw InvalidArgument("risk_profile: values and weights must be non-empty and of equal size");
  const double total = weights.sum();
  if (!(total > 0) || (weights.array() < 0).any()) throw InvalidArgument("risk_profile: weights must be >= 0 with a positive sum");
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int p, int q) { return values[p] < values[q]; });

  RiskProfile out;
  out.mean = values.dot(weights) / total;
  // integral_0^c VaR_g dg: the lowest c of probability mass, value by value
  auto lower_integral = [&](double c) {
    double acc = 0, integral = 0;
    for (int i : order) {
      const double take = std::min(weights[i] / total, c - acc);
      if (take <= 0) break;
      integral += take * values[i];
      acc += take;
    }
    return integral;
  };
  for (double c : levels) {
    double acc = 0, var = values[order.back()];
    for (int i : order) {
      acc += weights[i] / total;
      if (acc >= c - kProbabilityTolerance) {
        var = values[i];
        break;
      }
    }
    out.var.push_back(var);
    out.cvar.push_back(lower_integral(c) / c);
  }
  for (std::size_t l = 0; l + 1 < levels.size(); ++l)
    out.rvar.push_back((lower_integral(levels[l + 1]) - lower_integral(levels[l])) / (levels[l + 1] - levels[l]));
  return out;
}

}  // namespace psd::dominance
