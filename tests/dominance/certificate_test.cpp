#include "psd/dominance/certificate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "psd/core/error.hpp"
#include "psd/dominance/subdominance.hpp"

namespace psd::dominance {

namespace {
SampleSet column(std::initializer_list<double> values, std::initializer_list<double> weights = {}) {
  Matrix f(static_cast<Eigen::Index>(values.size()), 1);
  Eigen::Index i = 0;
  for (double v : values) f(i++, 0) = v;
  Vector w(static_cast<Eigen::Index>(weights.size()));
  i = 0;
  for (double v : weights) w[i++] = v;
  return SampleSet(f, w);
}
}  // namespace

// docs/math.md's worked example: rewards 1, 2, 3 (uniform), epsilon 0.2
TEST(Certificate, OneDimensionalShiftByHand) {
  const auto s = shifted_distribution(column({2, 1, 3}), 0.2, Sense::kReward);
  ASSERT_EQ(s.points.rows(), 3);
  EXPECT_EQ(s.points(0, 0), 1);
  EXPECT_EQ(s.points(2, 0), 3);
  EXPECT_NEAR(s.mass[0], 1.0 / 3 - 0.2, 1e-15);  // [F - eps]_+ at the lowest value
  EXPECT_NEAR(s.mass[1], 1.0 / 3, 1e-15);
  EXPECT_NEAR(s.mass[2], 1.0 / 3, 1e-15);
  EXPECT_NEAR(s.unrealizable_mass, 0.2, 1e-15);  // the epsilon at the unreachable best value
  EXPECT_EQ(s.negative_mass, 0.0);
  EXPECT_EQ(s.grid_points, 3);
}

TEST(Certificate, OneDimensionalDominatorIsCertifiedAndAnEmpiricalDominatorIsNot) {
  const SampleSet demos = column({1, 2, 3});
  // the unrealizable 0.2 goes to the best demonstration (3): beating the
  // shifted distribution needs P(r >= 3) >= 1/3 + 0.2 and P(r >= 2) >= 2/3 + 0.2
  const auto strong = certify_generalization(column({3, 2}, {0.6, 0.4}), demos, 0.2, Sense::kReward);
  EXPECT_TRUE(strong.certified);
  EXPECT_EQ(strong.matched_value, 0.0);
  EXPECT_EQ(strong.worst_case_demo, 2);
  EXPECT_NEAR(strong.confidence, std::max(0.0, 1 - 3 * std::exp(-2 * 3 * 0.04)), 1e-15);
  const SampleSet weak = column({3, 2}, {0.5, 0.5});
  // it dominates the demonstrations themselves (matched subdominance 0) ...
  EXPECT_EQ(matched_subdominance(weak, demos, Vector::Ones(1), 0.0, Sense::kReward).value, 0.0);
  // ... but not the epsilon-shifted distribution
  const auto c = certify_generalization(weak, demos, 0.2, Sense::kReward);
  EXPECT_FALSE(c.certified);
  EXPECT_NEAR(c.matched_value, (1.0 / 3 + 0.2 - 0.5) * 1.0, 1e-12);  // the missing mass at 3, one unit short
}

TEST(Certificate, CostSenseIsTheRewardSenseNegated) {
  const auto r = certify_generalization(column({3, 2}, {0.6, 0.4}), column({1, 2, 3}), 0.2, Sense::kReward);
  const auto c = certify_generalization(column({-3, -2}, {0.6, 0.4}), column({-1, -2, -3}), 0.2, Sense::kCost);
  EXPECT_EQ(r.certified, c.certified);
  EXPECT_EQ(r.matched_value, c.matched_value);
  EXPECT_EQ(r.unrealizable_mass, c.unrealizable_mass);
}

TEST(Certificate, TwoDimensionalUnrealizableCornerIsSetApart) {
  // rewards (1, 0) and (0, 1): the shifted CMF puts epsilon at (1, 1), which
  // no demonstration reaches (unrealizable), and epsilon at infinity
  Matrix d(2, 2);
  d << 1, 0, 0, 1;
  const SampleSet demos(d);
  const auto s = shifted_distribution(demos, 0.1, Sense::kReward);
  ASSERT_EQ(s.points.rows(), 2);
  EXPECT_NEAR(s.mass.sum(), 0.8, 1e-15);
  EXPECT_NEAR(s.unrealizable_mass, 0.2, 1e-15);
  Matrix best(1, 2);
  best << 1, 1;
  EXPECT_TRUE(certify_generalization(SampleSet(best), demos, 0.1, Sense::kReward).certified);
  // the demonstrations themselves: the worst case puts 0.2 more on one of them
  const auto self = certify_generalization(demos, demos, 0.1, Sense::kReward);
  EXPECT_FALSE(self.certified);
  EXPECT_NEAR(self.matched_value, 0.1, 1e-12);
}

TEST(Certificate, RejectsEpsilonOutsideTheUnitInterval) {
  EXPECT_THROW(shifted_distribution(column({1, 2}), 0.0, Sense::kCost), InvalidArgument);
  EXPECT_THROW(shifted_distribution(column({1, 2}), 1.5, Sense::kCost), InvalidArgument);
}

}  // namespace psd::dominance
