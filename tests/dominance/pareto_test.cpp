#include "psd/dominance/pareto.hpp"

#include <gtest/gtest.h>

namespace psd::dominance {

TEST(ParetoDominance, HandComputedFrequencies) {
  Matrix demo(3, 2), imit(3, 2);
  demo << 2, 2, 5, 0, 0, 5;
  imit << 1, 1, 2, 3, 5, 0;
  Vector w(3);
  w << 0.5, 0.25, 0.25;
  const SampleSet demos(demo), imitator(imit, w);
  const auto p = pareto_dominance(imitator, demos, Sense::kCost);
  // demo (2,2): only (1,1) -> 0.5; demo (5,0): (5,0) ties -> 0.25; demo (0,5): none
  EXPECT_DOUBLE_EQ(p.per_demo[0], 0.5);
  EXPECT_DOUBLE_EQ(p.per_demo[1], 0.25);
  EXPECT_DOUBLE_EQ(p.per_demo[2], 0.0);
  EXPECT_DOUBLE_EQ(p.min, 0.0);
  EXPECT_DOUBLE_EQ(p.max, 0.5);
  EXPECT_DOUBLE_EQ(p.avg, 0.25);
  // reward sense reverses the comparisons
  const auto r = pareto_dominance(imitator, demos, Sense::kReward);
  EXPECT_DOUBLE_EQ(r.per_demo[0], 0.25);  // (2,3) >= (2,2)
}

TEST(ParetoFront, KeepsOnlyNonDominatedRowsAndOneOfEachDuplicate) {
  Matrix f(5, 2);
  f << 1, 5, 2, 2, 3, 3, 2, 2, 5, 1;
  const auto front = pareto_front(SampleSet(f), Sense::kCost);
  EXPECT_EQ(front, (std::vector<int>{0, 1, 4}));
}

}  // namespace psd::dominance
