#include "psd/stats/stats.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "psd/core/error.hpp"
#include "psd/core/interrupt.hpp"
#include "psd/core/rng.hpp"

namespace psd::stats {

namespace {
Vector v(std::initializer_list<double> x) {
  Vector out(static_cast<Eigen::Index>(x.size()));
  Eigen::Index i = 0;
  for (double e : x) out[i++] = e;
  return out;
}
}  // namespace

TEST(Stats, PointEstimatesByHand) {
  EXPECT_DOUBLE_EQ(mean(v({1, 2, 3, 10})), 4.0);
  EXPECT_DOUBLE_EQ(median(v({3, 1, 10, 2})), 2.5);
  EXPECT_DOUBLE_EQ(median(v({3, 1, 2})), 2.0);
  // eight values: two cut from each end, the mean of 3, 4, 5, 6
  EXPECT_DOUBLE_EQ(iqm(v({8, 1, 7, 2, 6, 3, 5, 4})), 4.5);
  // five values: one cut from each end (floor(5 / 4)), the outlier gone
  EXPECT_DOUBLE_EQ(iqm(v({0, 1, 2, 3, 1000})), 2.0);
  EXPECT_DOUBLE_EQ(iqm(v({5, 7, 9})), 7.0);  // n < 4: nothing cut, the mean
  EXPECT_EQ(parse_statistic("iqm"), Statistic::kIqm);
  EXPECT_THROW(parse_statistic("mode"), InvalidArgument);
  EXPECT_THROW(mean(Vector()), InvalidArgument);
  EXPECT_THROW(median(v({1, NAN})), InvalidArgument);
}

TEST(Stats, TheBootstrapStopsWhenTheCallersInterruptCheckSaysSo) {
  Vector x = Vector::LinSpaced(40, 0.0, 1.0);
  BootstrapOptions o;
  for (int jobs : {1, 2}) {
    o.jobs = jobs;
    ScopedInterruptCheck stop([] { return true; });
    EXPECT_THROW(bootstrap_ci(x, function_of(Statistic::kMean), o), Interrupted) << jobs << " jobs";
  }
}

TEST(Stats, BootstrapIntervalsAreSeededAndIndependentOfThreads) {
  Rng rng(4);
  Vector x(40);
  for (auto& e : x) e = rng.normal();
  BootstrapOptions o;
  o.seed = 11;
  o.jobs = 1;
  const Interval one = bootstrap_ci(x, function_of(Statistic::kMean), o);
  o.jobs = 2;
  const Interval two = bootstrap_ci(x, function_of(Statistic::kMean), o);
  EXPECT_EQ(one.low, two.low);
  EXPECT_EQ(one.high, two.high);
  EXPECT_DOUBLE_EQ(one.estimate, mean(x));
  EXPECT_EQ(one.n, 40);
  EXPECT_LT(one.low, one.estimate);
  EXPECT_GT(one.high, one.estimate);
  // close to the normal interval mean +- 1.96 s / sqrt(n) (within 15 % of its half-width)
  const double s = std::sqrt((x.array() - x.mean()).square().sum() / 39.0), half = 1.96 * s / std::sqrt(40.0);
  EXPECT_NEAR(one.high - one.low, 2 * half, 0.3 * half);
  // the interval's ends are the distribution's 2.5 % and 97.5 % quantiles
  std::vector<double> dist = bootstrap_distribution(x, function_of(Statistic::kMean), o);
  ASSERT_EQ(dist.size(), 10000u);
  std::sort(dist.begin(), dist.end());
  EXPECT_NEAR(one.low, dist[249] + 0.975 * (dist[250] - dist[249]), 1e-12);  // numpy's linear interpolation at 0.025 (B - 1)
  o.seed = 12;
  EXPECT_NE(bootstrap_ci(x, function_of(Statistic::kMean), o).low, one.low);
  // a constant sample: a point interval
  const Interval flat = bootstrap_ci(v({2, 2, 2}), function_of(Statistic::kIqm), o);
  EXPECT_EQ(flat.low, 2.0);
  EXPECT_EQ(flat.high, 2.0);
  // a wider level, a wider interval
  o.confidence = 0.99;
  const Interval wide = bootstrap_ci(x, function_of(Statistic::kMean), o);
  EXPECT_LT(wide.low, one.low);
  o.confidence = 1.0;
  EXPECT_THROW(bootstrap_ci(x, function_of(Statistic::kMean), o), InvalidArgument);
  o.confidence = 0.95;
  o.n_resamples = 10;
  EXPECT_THROW(bootstrap_ci(x, function_of(Statistic::kMean), o), InvalidArgument);
}

TEST(Stats, StratifiedBootstrapResamplesWithinEachTask) {
  // two tasks far apart: a pooled resample keeps 3 values of each, so the
  // pooled mean stays between the tasks' means; an unstratified one would not
  const std::vector<Vector> tasks{v({0, 0.1, 0.2}), v({10, 10.1, 10.2})};
  BootstrapOptions o;
  o.n_resamples = 2000;
  const Interval i = bootstrap_ci(tasks, function_of(Statistic::kMean), o);
  EXPECT_NEAR(i.estimate, 5.1, 1e-12);
  EXPECT_GT(i.low, 5.0);
  EXPECT_LT(i.high, 5.2);
  EXPECT_EQ(i.n, 6);
}

TEST(Stats, PairedIntervalsAreOfTheDifferences) {
  const Vector x = v({0.5, 0.6, 0.7, 0.8, 0.9}), y = v({0.1, 0.2, 0.3, 0.4, 0.5});
  const Interval d = paired_ci(x, y, function_of(Statistic::kMean), {});
  EXPECT_DOUBLE_EQ(d.estimate, 0.4);
  EXPECT_NEAR(d.low, 0.4, 1e-12);  // every difference is 0.4
  EXPECT_NEAR(d.high, 0.4, 1e-12);
  EXPECT_THROW(paired_ci(x, v({1}), function_of(Statistic::kMean), {}), InvalidArgument);
}

TEST(Stats, ProbabilityOfImprovementIsTheMannWhitneyStatistic) {
  // x over y: pairs won 1, 1, 0.5 (a tie), 0 of 4 -> (1 + 1 + 0.5 + 0) / 4
  EXPECT_DOUBLE_EQ(probability_of_improvement(v({2, 1}), v({1, 3})), 0.25 * (1 + 0.5 + 0 + 0));
  EXPECT_DOUBLE_EQ(probability_of_improvement(v({5, 6}), v({1, 2, 3})), 1.0);
  EXPECT_DOUBLE_EQ(probability_of_improvement(v({1, 2}), v({1, 2})), 0.5);
  const Interval i = probability_of_improvement_ci(v({5, 6, 7}), v({1, 2, 3}), {});
  EXPECT_EQ(i.low, 1.0);
  EXPECT_EQ(i.high, 1.0);
}

TEST(Stats, ExactTestsByHand) {
  // five positive differences: P(K = 5) = 1/32 on each side
  const TestResult s = sign_test(v({1, 2, 3, 4, 5}));
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.p_value, 2.0 / 32);
  EXPECT_DOUBLE_EQ(sign_test(v({1, -1, 0, 2})).p_value, 1.0);  // 2 of 3 (the zero dropped): 2 min(7/8, 4/8) > 1
  EXPECT_EQ(sign_test(v({1, -1, 0, 2})).n, 3);
  // Wilcoxon: all five positive, W+ = 15 reached by one pattern of 32
  const TestResult w = wilcoxon(v({0.1, 0.2, 0.3, 0.4, 0.5}));
  EXPECT_DOUBLE_EQ(w.p_value, 2.0 / 32);
  EXPECT_EQ(w.statistic, 0.0);
  // one negative of rank 1: W- = 1; P(W+ >= 14) = 2/32 -> p = 4/32
  const TestResult w1 = wilcoxon(v({-0.1, 0.2, 0.3, 0.4, 0.5}));
  EXPECT_EQ(w1.statistic, 1.0);
  EXPECT_DOUBLE_EQ(w1.p_value, 4.0 / 32);
  // ties: |d| = 1, 1 get rank 1.5 each; all positive -> p = 2 / 4
  EXPECT_DOUBLE_EQ(wilcoxon(v({1, 1})).p_value, 0.5);
  EXPECT_EQ(wilcoxon(v({0, 0})).p_value, 1.0);
}

TEST(Stats, HolmAdjustsStepDownAndKeepsTheOrder) {
  const std::vector<double> a = holm({0.01, 0.04, 0.03});
  ASSERT_EQ(a.size(), 3u);
  EXPECT_DOUBLE_EQ(a[0], 0.03);  // 3 x 0.01
  EXPECT_DOUBLE_EQ(a[2], 0.06);  // 2 x 0.03
  EXPECT_DOUBLE_EQ(a[1], 0.06);  // max(1 x 0.04, 0.06): monotone
  EXPECT_EQ(holm({0.6, 0.9})[0], 1.0);  // capped at 1
  EXPECT_THROW(holm({1.5}), InvalidArgument);
}

}  // namespace psd::stats
