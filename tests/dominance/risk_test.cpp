#include "psd/dominance/risk.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"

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

namespace {
// An independent reference for integer weights: replicate value i weight_i
// times; the quantile function is then constant on each [t/T, (t+1)/T) and
// integral_0^c VaR_g dg is a sum of whole cells plus a part of one.
double replicated_lower_integral(const Vector& x, const Vector& w, double c) {
  std::vector<double> copies;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    for (int r = 0; r < static_cast<int>(w[i]); ++r) copies.push_back(x[i]);
  std::sort(copies.begin(), copies.end());
  const double cell = 1.0 / static_cast<double>(copies.size());
  double integral = 0;
  for (std::size_t t = 0; t < copies.size(); ++t) {
    const double from = static_cast<double>(t) * cell;
    if (from >= c) break;
    integral += (std::min(c, from + cell) - from) * copies[t];
  }
  return integral;
}
}  // namespace

TEST(RiskProfile, ZeroWeightSamplesDoNotStopTheIntegrals) {
  // the sample 1.5 has weight 0 and sorts between 1 and 2: it must not end the
  // lower integral (it did: CVaR_0.5 came out as 1 / 0.5 * 0.25)
  Vector x(5), w(5);
  x << 4, 1, 1.5, 3, 2;
  w << 1, 1, 0, 1, 1;
  const auto r = risk_profile(x, w, {0.25, 0.5, 0.75, 1.0});
  EXPECT_DOUBLE_EQ(r.var[1], 2);
  EXPECT_DOUBLE_EQ(r.cvar[1], 1.5);
  EXPECT_DOUBLE_EQ(r.cvar[3], 2.5);
  EXPECT_DOUBLE_EQ(r.rvar[0], 2);
  EXPECT_DOUBLE_EQ(r.rvar[2], 4);
}

TEST(RiskProfile, AgreesWithReplicatedSamplesOnZeroWeightsAndTies) {
  Rng rng(5);
  const std::vector<double> levels{0.05, 0.1, 0.2, 0.25, 0.3, 0.5, 0.6, 0.75, 0.9, 0.95, 1.0};
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + static_cast<int>(rng.uniform_int(12));
    Vector x(n), w(n);
    for (int i = 0; i < n; ++i) {
      x[i] = static_cast<double>(rng.uniform_int(5)) - 2.0;  // few distinct values: ties
      w[i] = static_cast<double>(rng.uniform_int(4));        // 0..3, zeros included
    }
    if (w.sum() == 0) w[0] = 1;
    const auto r = risk_profile(x, w, levels);
    for (std::size_t l = 0; l < levels.size(); ++l) {
      const double c = levels[l];
      EXPECT_NEAR(r.cvar[l], replicated_lower_integral(x, w, c) / c, 1e-12) << "trial " << trial << " level " << c;
      if (l + 1 < levels.size()) {
        const double d = levels[l + 1];
        EXPECT_NEAR(r.rvar[l], (replicated_lower_integral(x, w, d) - replicated_lower_integral(x, w, c)) / (d - c), 1e-10)
            << "trial " << trial << " levels " << c << ", " << d;
      }
    }
  }
}

TEST(RiskProfile, RefusesNaNAndInfiniteValues) {
  Vector x(3), w = Vector::Ones(3);
  x << 1, std::numeric_limits<double>::quiet_NaN(), 2;
  EXPECT_THROW(risk_profile(x, w, {0.5}), InvalidArgument);
  x[1] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(risk_profile(x, w, {0.5}), InvalidArgument);
  x[1] = 0;
  w[2] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(risk_profile(x, w, {0.5}), InvalidArgument);
}

TEST(RiskProfile, RejectsBadLevels) {
  Vector x = Vector::Ones(2), w = Vector::Ones(2);
  EXPECT_THROW(risk_profile(x, w, {0.0}), InvalidArgument);
  EXPECT_THROW(risk_profile(x, w, {0.5, 0.5}), InvalidArgument);
  EXPECT_THROW(risk_profile(x, w, {1.5}), InvalidArgument);
}

}  // namespace psd::dominance
