#include "psd/dominance/risk.hpp"

#include <gtest/gtest.h>

#include "psd/core/error.hpp"

namespace psd::dominance {

TEST(RiskProfile, HandComputedDiscreteMeasures) {
  Vector x(4), w(4);
  x << 4, 1, 3, 2;
  w << 0.25, 0.25, 0.25, 0.25;
  const auto r = risk_profile(x, w, {0.25, 0.5, 1.0});
  EXPECT_DOUBLE_EQ(r.mean, 2.5);
  EXPECT_DOUBLE_EQ(r.var[0], 1);   // P(X <= 1) = 0.25 reaches 0.25
  EXPECT_DOUBLE_EQ(r.var[1], 2);
  EXPECT_DOUBLE_EQ(r.var[2], 4);
  EXPECT_DOUBLE_EQ(r.cvar[0], 1);
  EXPECT_DOUBLE_EQ(r.cvar[1], 1.5);
  EXPECT_DOUBLE_EQ(r.cvar[2], 2.5);  // CVaR_1 is the mean
  EXPECT_DOUBLE_EQ(r.rvar[0], 2);    // (1.5*0.5 - 0.25) / 0.25
  EXPECT_DOUBLE_EQ(r.rvar[1], 3.5);
}

TEST(RiskProfile, QuarterLevelOfTwelveSamplesIsTheThirdValue) {
  Vector x(12), w = Vector::Constant(12, 1.0 / 12);
  for (int i = 0; i < 12; ++i) x[i] = i + 1;  // 12 x 1/12 accumulates rounding
  const auto r = risk_profile(x, w, {0.25});
  EXPECT_DOUBLE_EQ(r.var[0], 3);
  EXPECT_NEAR(r.cvar[0], 2.0, 1e-12);
}

TEST(RiskProfile, RejectsBadLevels) {
  Vector x = Vector::Ones(2), w = Vector::Ones(2);
  EXPECT_THROW(risk_profile(x, w, {0.0}), InvalidArgument);
  EXPECT_THROW(risk_profile(x, w, {0.5, 0.5}), InvalidArgument);
  EXPECT_THROW(risk_profile(x, w, {1.5}), InvalidArgument);
}

}  // namespace psd::dominance
