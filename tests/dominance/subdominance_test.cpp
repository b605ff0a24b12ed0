#include "psd/dominance/subdominance.hpp"

#include <gtest/gtest.h>

#include "psd/core/error.hpp"
#include "test_util.hpp"

namespace psd::dominance {

TEST(Subdominance, HandComputedInBothSenses) {
  Vector x(2), y(2), alpha(2);
  x << 3, 1;  // imitator
  y << 2, 4;  // demonstration
  alpha << 1, 2;
  // cost: [1*(3-2)+0.5]_+ + [2*(1-4)+0.5]_+ = 1.5 + 0
  EXPECT_DOUBLE_EQ(subdominance(x, y, alpha, 0.5, Sense::kCost), 1.5);
  // reward: [1*(2-3)+0.5]_+ + [2*(4-1)+0.5]_+ = 0 + 6.5
  EXPECT_DOUBLE_EQ(subdominance(x, y, alpha, 0.5, Sense::kReward), 6.5);
  EXPECT_THROW(subdominance(x, y, Vector::Zero(2), 0.0, Sense::kCost), InvalidArgument);
  EXPECT_THROW(subdominance(x, y, alpha, -1.0, Sense::kCost), InvalidArgument);
}

TEST(MatchedSubdominance, FigureOneTwoModesIsZeroForTheMixture) {
  // demonstrations from two modes; the imitator improves each mode
  Matrix demo(4, 2), imit(2, 2);
  demo << 10, 1, 11, 0, 5, 4, 6, 3;
  imit << 9, 0, 5, 2;
  const SampleSet demos(demo), imitator(imit);
  const auto m = matched_subdominance(imitator, demos, Vector::Ones(2), 0.0, Sense::kCost);
  EXPECT_EQ(m.value, 0.0);
  // the compromise (8, 2) is better on average but cannot cover both modes
  Matrix mid(1, 2);
  mid << 8, 2;
  const auto c = matched_subdominance(SampleSet(mid), demos, Vector::Ones(2), 0.0, Sense::kCost);
  // pairs: (10,1):1 (11,0):2 (5,4):3 (6,3):2, each with mass 1/4
  EXPECT_DOUBLE_EQ(c.value, 2.0);
}

}  // namespace psd::dominance
