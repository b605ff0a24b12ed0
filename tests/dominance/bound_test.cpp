#include "psd/dominance/bound.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "psd/core/error.hpp"

namespace psd::dominance {

TEST(GeneralizationBound, ClosedFormAndInverse) {
  // N = 100, K = 2, eps = 0.2: 1 - 200 exp(-8)
  EXPECT_NEAR(generalization_confidence(100, 2, 0.2), 1 - 200 * std::exp(-8.0), 1e-15);
  const double eps = generalization_epsilon(100, 2, 0.9);
  EXPECT_NEAR(generalization_confidence(100, 2, eps), 0.9, 1e-12);
  EXPECT_EQ(generalization_confidence(10, 3, 0.01), 0.0);  // vacuous, clamped
  EXPECT_THROW(generalization_confidence(0, 1, 0.1), InvalidArgument);
  EXPECT_THROW(generalization_epsilon(10, 1, 1.0), InvalidArgument);
}

}  // namespace psd::dominance
