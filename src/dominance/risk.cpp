#include "psd/dominance/risk.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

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
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) throw InvalidArgument(fmt::format("risk_profile: value {} is {}, must be finite", i, values[i]));
    if (!std::isfinite(weights[i]) || weights[i] < 0)
      throw InvalidArgument(fmt::format("risk_profile: weight {} is {}, must be finite and >= 0", i, weights[i]));
  }
  const double total = weights.sum();
  if (!(total > 0) || !std::isfinite(total)) throw InvalidArgument("risk_profile: weights must have a positive finite sum");

  // the samples that carry probability, by increasing value (ties keep their order)
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(values.size()));
  for (int i = 0; i < values.size(); ++i)
    if (weights[i] > 0) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](int p, int q) { return values[p] < values[q]; });
  const std::size_t n = order.size();
  // cumulative probability F_t and lower integral I_t = integral_0^{F_t} VaR_g dg after sample t
  std::vector<double> cum(n), integral(n);
  double acc = 0, area = 0;
  for (std::size_t t = 0; t < n; ++t) {
    const double p = weights[order[t]] / total;
    acc += p;
    area += p * values[order[t]];
    cum[t] = acc;
    integral[t] = area;
  }

  RiskProfile out;
  out.mean = values.dot(weights) / total;
  // One pass over the levels (increasing) with two pointers into the samples:
  // VaR_c is the first value whose cumulative probability reaches c (within
  // kProbabilityTolerance); integral_0^c VaR is exact: the whole samples below
  // c plus the part of the sample that straddles it. O(N log N + L) in all.
  std::vector<double> lower(levels.size());
  std::size_t at_var = 0, at_integral = 0;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    const double c = levels[l];
    while (at_var + 1 < n && cum[at_var] < c - kProbabilityTolerance) ++at_var;
    out.var.push_back(values[order[at_var]]);
    while (at_integral < n && cum[at_integral] < c) ++at_integral;
    if (at_integral == n) {
      lower[l] = integral[n - 1];  // c beyond the rounded total: everything
    } else {
      const double below = at_integral ? cum[at_integral - 1] : 0.0;
      const double area_below = at_integral ? integral[at_integral - 1] : 0.0;
      lower[l] = area_below + (c - below) * values[order[at_integral]];
    }
    out.cvar.push_back(lower[l] / c);
  }
  for (std::size_t l = 0; l + 1 < levels.size(); ++l)
    out.rvar.push_back((lower[l + 1] - lower[l]) / (levels[l + 1] - levels[l]));
  return out;
}

}  // namespace psd::dominance
