#include "psd/dominance/stochastic.hpp"

#include "dominance/sorted_rewards.hpp"

#include <gtest/gtest.h>

#include "psd/core/interrupt.hpp"
#include "test_util.hpp"

namespace psd::dominance {

TEST(StochasticDominance, HandComputedCostSense) {
  Matrix demo(2, 1), better(2, 1), crossing(2, 1);
  demo << 2, 4;
  better << 1, 4;    // CDF of cost never below the demos'
  crossing << 1, 5;  // better at the low end, worse at the high end
  const SampleSet demos(demo);
  const Vector theta = Vector::Ones(1);
  const auto b = stochastic_dominance(SampleSet(better), demos, theta, Sense::kCost);
  EXPECT_TRUE(b.weak);
  EXPECT_TRUE(b.strict);
  const auto c = stochastic_dominance(SampleSet(crossing), demos, theta, Sense::kCost);
  EXPECT_FALSE(c.weak);
  const auto same = stochastic_dominance(demos, demos, theta, Sense::kCost);
  EXPECT_TRUE(same.weak);
  EXPECT_FALSE(same.strict);
  // in reward sense "crossing" is not dominant either, "better" is dominated
  EXPECT_FALSE(stochastic_dominance(SampleSet(better), demos, theta, Sense::kReward).weak);
}

TEST(StochasticDominance, NearTiesCountAsEqual) {
  Matrix demo(1, 1), imit(1, 1);
  demo << 1.0;
  imit << 1.0 + 1e-12;  // within 1e-9 (1 + |x|): equal, so weak dominance holds
  const auto d = stochastic_dominance(SampleSet(imit), SampleSet(demo), Vector::Ones(1), Sense::kCost);
  EXPECT_TRUE(d.weak);
  EXPECT_FALSE(d.strict);
}

TEST(DominanceRate, DoesNotDependOnThreadCount) {
  Rng rng(41);
  const SampleSet imit = test::random_set(rng, 40, 3, 6), demos = test::random_set(rng, 30, 3, 6);
  Rng wr(5);
  const Matrix thetas = random_simplex_weights(500, 3, wr);
  const auto one = dominance_rate(imit, demos, thetas, Sense::kCost, 1);
  const auto two = dominance_rate(imit, demos, thetas, Sense::kCost, 2);
  EXPECT_EQ(one.rate, two.rate);
  EXPECT_EQ(one.strict_rate, two.strict_rate);
  for (int t = 0; t < 500; ++t) {
    const auto single = stochastic_dominance(imit, demos, thetas.row(t).transpose(), Sense::kCost);
    ASSERT_EQ(single.weak, one.per_weight[t].weak);
    ASSERT_EQ(single.strict, one.per_weight[t].strict);
  }
}

TEST(DominanceRate, StopsWhenTheCallersInterruptCheckSaysSo) {
  Rng rng(42);
  const SampleSet imit = test::random_set(rng, 40, 3, 6), demos = test::random_set(rng, 30, 3, 6);
  Rng wr(6);
  const Matrix thetas = random_simplex_weights(500, 3, wr);
  for (int jobs : {1, 2}) {
    ScopedInterruptCheck stop([] { return true; });
    EXPECT_THROW(dominance_rate(imit, demos, thetas, Sense::kCost, jobs), Interrupted) << jobs << " jobs";
  }
}

TEST(DominanceRate, RandomWeightsAreSeeded) {
  Rng a(7), b(7);
  EXPECT_EQ(random_simplex_weights(10, 4, a), random_simplex_weights(10, 4, b));
}

TEST(StochasticDominance, SortedRewardsStayOrderedBeyondTheIndexBitFastPath) {
  // 2^22 + 1 rows: the key fast path used to allow 24 index bits, which
  // replaced 23 low bits of each double and could order values 1.5e-9
  // apart (relative) by row index instead, beyond kTieTolerance
  const Eigen::Index n = (Eigen::Index{1} << 22) + 1;
  Matrix f(n, 1);
  // values from 2^20 up, 1.5e-3 apart (1.4e-9 relative: more than the tie
  // tolerance, less than a 23-bit blur at this exponent), falling with the index
  for (Eigen::Index i = 0; i < n; ++i) f(i, 0) = 1048576.0 + 1.5e-3 * static_cast<double>(n - i);
  const SampleSet set(std::move(f));
  std::vector<detail::Atom> out;
  std::vector<std::uint64_t> keys;
  Vector scores;
  detail::sorted_rewards(set, Vector::Ones(1), 1.0, out, keys, scores);
  ASSERT_EQ(static_cast<Eigen::Index>(out.size()), n);
  Eigen::Index misordered = 0;
  for (Eigen::Index r = 0; r + 1 < n; ++r)
    if (out[r + 1].first < out[r].first - kTieTolerance * (1 + std::abs(out[r].first))) ++misordered;
  EXPECT_EQ(misordered, 0);
}

}  // namespace psd::dominance
