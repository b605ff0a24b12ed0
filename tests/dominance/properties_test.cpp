// Theorems 3.3 and 3.6 and Lemma B.1 as seeded random properties.
#include <gtest/gtest.h>

#include "psd/dominance/pss.hpp"
#include "psd/dominance/stochastic.hpp"
#include "psd/dominance/match.hpp"
#include "test_util.hpp"

namespace psd::dominance {

namespace {
// an imitator built to dominate: each demonstration improved by a random
// non-negative amount in every feature (cost sense)
SampleSet improved_copy(Rng& rng, const SampleSet& demos) {
  Matrix f = demos.features();
  for (Eigen::Index i = 0; i < f.rows(); ++i)
    for (Eigen::Index k = 0; k < f.cols(); ++k) f(i, k) -= static_cast<double>(rng.uniform_int(3));
  return SampleSet(f, demos.weights());
}
}  // namespace

TEST(Properties, ZeroMatchedSubdominanceImpliesDominanceForEverySampledTheta) {
  Rng rng(61);
  int zero_cases = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const SampleSet demos = test::random_set(rng, 6, 3, 5);
    const SampleSet imit = trial % 2 ? improved_copy(rng, demos) : test::random_set(rng, 6, 3, 5);
    Vector alpha(3);
    alpha << 0.5 + rng.uniform(), 0.5 + rng.uniform(), 0.5 + rng.uniform();
    const double m = match(imit, demos, MatchOptions{MatchSolver::kExact, std::nullopt, {}, alpha, 0.0, Sense::kCost}).value;
    if (m > 1e-12) continue;
    ++zero_cases;
    Rng wr(static_cast<std::uint64_t>(trial));
    const auto rate = dominance_rate(imit, demos, random_simplex_weights(300, 3, wr), Sense::kCost);
    EXPECT_EQ(rate.rate, 1.0) << "trial " << trial;
  }
  EXPECT_GE(zero_cases, 15);
}

TEST(Properties, PssZeroIffWeakDominanceForAllTheta) {
  Rng rng(62);
  int zero = 0, positive = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const SampleSet demos = test::random_set(rng, 5, 2, 6);
    const SampleSet imit = trial % 3 == 0 ? improved_copy(rng, demos) : test::random_set(rng, 5, 2, 6);
    const auto pss = pluralistic_subdominance(imit, demos, Sense::kCost);
    ASSERT_TRUE(pss.exact);
    if (pss.lower <= 1e-12) {
      ++zero;
      // => dominance at every theta: check a dense set of directions
      for (int s = 0; s <= 200; ++s) {
        Vector theta(2);
        theta << s / 200.0, 1 - s / 200.0;
        ASSERT_TRUE(stochastic_dominance(imit, demos, theta, Sense::kCost).weak) << "trial " << trial;
      }
    } else {
      ++positive;
      // <= : a positive value is witnessed by a theta where dominance fails
      EXPECT_FALSE(stochastic_dominance(imit, demos, pss.theta, Sense::kCost).weak) << "trial " << trial;
    }
  }
  EXPECT_GT(zero, 5);
  EXPECT_GT(positive, 5);
}

TEST(Properties, LemmaB1MatchedSubdominanceBoundsPssAndGrowsWithMargin) {
  Rng rng(63);
  for (int trial = 0; trial < 40; ++trial) {
    const int k = 2 + trial % 2;
    const SampleSet demos = test::random_set(rng, 7, k, 6), imit = test::random_set(rng, 6, k, 6);
    const auto pss = pluralistic_subdominance(imit, demos, Sense::kCost, {.max_nodes = 200});
    const double m0 = match(imit, demos, MatchOptions{MatchSolver::kExact, std::nullopt, {}, Vector::Ones(k), 0.0, Sense::kCost}).value;
    const double m1 = match(imit, demos, MatchOptions{MatchSolver::kExact, std::nullopt, {}, Vector::Ones(k), 0.5, Sense::kCost}).value;
    EXPECT_LE(pss.lower, m0 + 1e-12);
    EXPECT_LE(pss.upper, m0 + 1e-9);
    EXPECT_LE(m0, m1 + 1e-12);
  }
}

}  // namespace psd::dominance
