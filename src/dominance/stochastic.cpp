#include "psd/dominance/stochastic.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <thread>
#include <utility>

#include <fmt/format.h>

#include "psd/core/error.hpp"
#include "psd/core/interrupt.hpp"
#include "psd/core/parallel.hpp"
#include "sorted_rewards.hpp"

namespace psd::dominance {

namespace {

void validate_theta(const Vector& theta, int k) {
  if (theta.size() != k) throw InvalidArgument(fmt::format("theta has {} entries but there are {} features", theta.size(), k));
  for (Eigen::Index i = 0; i < k; ++i)
    if (!std::isfinite(theta[i]) || theta[i] < 0)
      throw InvalidArgument(fmt::format("theta[{}] = {} must be finite and >= 0 (conical weights)", i, theta[i]));
}

}  // namespace

namespace detail {

std::uint64_t sortable_bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return (u >> 63) ? ~u : (u | 0x8000000000000000ULL);
}

// Fast path: sort integer keys whose low bits hold the row index. Replacing b
// low bits of a double blurs values closer than 2^-(52 - b) relative; with at
// most 20 index bits that is 2.3e-10, inside kTieTolerance (1e-9), and tied
// values are merged by compare_cdfs anyway. Larger sets sort (value, weight)
// pairs.
void sorted_rewards(const SampleSet& set, const Vector& theta, double sign, std::vector<Atom>& out,
                    std::vector<std::uint64_t>& keys, Vector& scores) {
  const Matrix& f = set.features();
  const Eigen::Index n = f.rows();
  scores.noalias() = f * theta;
  out.resize(n);
  int index_bits = 1;
  while ((Eigen::Index{1} << index_bits) < n) ++index_bits;
  if (index_bits <= kMaxIndexBits) {
    const std::uint64_t mask = (std::uint64_t{1} << index_bits) - 1;
    keys.resize(n);
    for (Eigen::Index i = 0; i < n; ++i)
      keys[i] = (sortable_bits(sign * scores[i]) & ~mask) | static_cast<std::uint64_t>(i);
    std::sort(keys.begin(), keys.end());
    for (Eigen::Index r = 0; r < n; ++r) {
      const auto i = static_cast<Eigen::Index>(keys[r] & mask);
      out[r] = {sign * scores[i], set.weights()[i]};
    }
    return;
  }
  for (Eigen::Index i = 0; i < n; ++i) out[i] = {sign * scores[i], set.weights()[i]};
  std::sort(out.begin(), out.end(), [](const Atom& p, const Atom& q) { return p.first < q.first; });
}

}  // namespace detail

namespace {
using detail::Atom;
using detail::sorted_rewards;

// Walks both sorted reward lists threshold by threshold (tied values merged)
// and compares the CDFs F_imit <= F_demo (imitator dominates).
StochasticDominance compare_cdfs(const std::vector<Atom>& imit, const std::vector<Atom>& demo) {
  StochasticDominance out{true, false};
  std::size_t p = 0, q = 0;
  double cdf_imit = 0, cdf_demo = 0;
  while (p < imit.size() || q < demo.size()) {
    // the next threshold is the smaller head; absorb every value tied with the chain
    double last = p < imit.size() && (q >= demo.size() || imit[p].first <= demo[q].first) ? imit[p].first : demo[q].first;
    for (bool grew = true; grew;) {
      grew = false;
      while (p < imit.size() && imit[p].first - last <= kTieTolerance * (1 + std::abs(last))) {
        last = std::max(last, imit[p].first);
        cdf_imit += imit[p++].second;
        grew = true;
      }
      while (q < demo.size() && demo[q].first - last <= kTieTolerance * (1 + std::abs(last))) {
        last = std::max(last, demo[q].first);
        cdf_demo += demo[q++].second;
        grew = true;
      }
    }
    if (p == imit.size() && q == demo.size()) break;  // both CDFs reach 1 at the last threshold
    if (cdf_imit > cdf_demo + kProbabilityTolerance) return {false, false};
    if (cdf_imit < cdf_demo - kProbabilityTolerance) out.strict = true;
  }
  return out;
}

}  // namespace

Vector linear_scores(const SampleSet& set, const Vector& theta) {
  validate_theta(theta, set.num_features());
  return set.features() * theta;
}

StochasticDominance stochastic_dominance(const SampleSet& imitator, const SampleSet& demos, const Vector& theta,
                                         Sense sense) {
  require_same_features(imitator, demos);
  validate_theta(theta, imitator.num_features());
  std::vector<Atom> imit, demo;
  std::vector<std::uint64_t> keys;
  Vector scores;
  sorted_rewards(imitator, theta, reward_sign(sense), imit, keys, scores);
  sorted_rewards(demos, theta, reward_sign(sense), demo, keys, scores);
  return compare_cdfs(imit, demo);
}

DominanceRate dominance_rate(const SampleSet& imitator, const SampleSet& demos, const Matrix& thetas, Sense sense,
                             int jobs) {
  require_same_features(imitator, demos);
  if (thetas.cols() != imitator.num_features())
    throw InvalidArgument(fmt::format("weights have {} columns but there are {} features", thetas.cols(),
                                      imitator.num_features()));
  const int count = static_cast<int>(thetas.rows());
  for (int t = 0; t < count; ++t) validate_theta(thetas.row(t).transpose(), imitator.num_features());
  DominanceRate out;
  out.num_weights = count;
  out.per_weight.resize(count);
  // chunks of 64 weights from the work queue, each with its own buffers
  constexpr int kChunk = 64;
  const double sign = reward_sign(sense);
  run_in_parallel(static_cast<std::size_t>((count + kChunk - 1) / kChunk), jobs, [&](std::size_t chunk) {
    check_interrupt();  // Ctrl-C from Python: asked on the calling thread, one of the workers
    std::vector<Atom> imit, demo;
    std::vector<std::uint64_t> keys;
    Vector scores, theta;
    const int begin = static_cast<int>(chunk) * kChunk, end = std::min(count, begin + kChunk);
    for (int t = begin; t < end; ++t) {
      theta = thetas.row(t).transpose();
      sorted_rewards(imitator, theta, sign, imit, keys, scores);
      sorted_rewards(demos, theta, sign, demo, keys, scores);
      out.per_weight[t] = compare_cdfs(imit, demo);
    }
  });
  int weak = 0, strict = 0;
  for (const auto& d : out.per_weight) {
    weak += d.weak;
    strict += d.strict;
  }
  out.rate = count ? static_cast<double>(weak) / count : 0.0;
  out.strict_rate = count ? static_cast<double>(strict) / count : 0.0;
  return out;
}

Matrix random_simplex_weights(int count, int k, Rng& rng) {
  if (count < 1) throw InvalidArgument("random_simplex_weights: count must be >= 1, got " + std::to_string(count));
  Matrix out(count, k);
  for (int t = 0; t < count; ++t) out.row(t) = rng.dirichlet_ones(k).transpose();
  return out;
}

}  // namespace psd::dominance
