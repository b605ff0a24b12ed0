#include "psd/dominance/bound.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "psd/core/error.hpp"

namespace psd::dominance {

namespace {
void check_nk(long n, long k) {
  if (n < 1) throw InvalidArgument("bound: N must be >= 1, got " + std::to_string(n));
  if (k < 1) throw InvalidArgument("bound: K must be >= 1, got " + std::to_string(k));
}
}  // namespace

double generalization_confidence(long n, long k, double epsilon) {
  check_nk(n, k);
  if (!(epsilon > 0) || !std::isfinite(epsilon)) throw InvalidArgument("bound: epsilon must be > 0, got " + std::to_string(epsilon));
  const double nd = static_cast<double>(n);
  return std::clamp(1.0 - nd * static_cast<double>(k) * std::exp(-2.0 * nd * epsilon * epsilon), 0.0, 1.0);
}

double generalization_epsilon(long n, long k, double confidence) {
  check_nk(n, k);
  if (!(confidence > 0) || !(confidence < 1))
    throw InvalidArgument("bound: confidence must be in (0, 1), got " + std::to_string(confidence));
  const double nd = static_cast<double>(n);
  const double arg = std::log(nd * static_cast<double>(k) / (1.0 - confidence));
  return std::sqrt(std::max(arg, 0.0) / (2.0 * nd));
}

EpsilonConfidence epsilon_and_confidence(long n, long k, std::optional<double> epsilon, std::optional<double> confidence) {
  if (epsilon.has_value() == confidence.has_value()) throw InvalidArgument("give exactly one of epsilon and confidence");
  if (epsilon) return {*epsilon, generalization_confidence(n, k, *epsilon)};
  return {generalization_epsilon(n, k, *confidence), *confidence};
}

}  // namespace psd::dominance
