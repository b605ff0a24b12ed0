#include "psd/env/grid_world.hpp"

#include <gtest/gtest.h>

#include <map>

#include "psd/core/error.hpp"
#include "psd/dominance/pareto.hpp"

namespace psd::env {

TEST(GridWorld, WallsKeepTheAgentInPlaceAndFeaturesCountCells) {
  const GridWorld w({"S.", "LG"}, 4);
  EXPECT_EQ(w.step(w.start(), 3), w.start());  // up into the wall
  EXPECT_EQ(w.step(w.start(), 0), 1);          // right
  EXPECT_EQ(w.features_of("RD"), (Vector(2) << 2, 0).finished());
  EXPECT_EQ(w.features_of("DR"), (Vector(2) << 1, 1).finished());
  EXPECT_EQ(w.features_of("URD"), (Vector(2) << 3, 0).finished());  // the bump ends on the white start
  EXPECT_THROW(w.features_of("R"), InvalidArgument);                // not at the goal
  EXPECT_THROW(w.features_of("RDR"), InvalidArgument);              // continues after the goal
  EXPECT_THROW(GridWorld({"S.", ".."}, 3), InvalidArgument);        // no goal
}

TEST(GridWorld, EnumerationCountsMatchBruteForceOverActionSequences) {
  const GridWorld w({"S.L", "L.G"}, 6);
  std::map<std::pair<int, int>, double> brute;
  // every action sequence of every length; count those that first reach the goal at their end
  for (int len = 1; len <= w.horizon(); ++len) {
    int total = 1;
    for (int i = 0; i < len; ++i) total *= 4;
    for (int code = 0; code < total; ++code) {
      int cell = w.start(), white = 0, red = 0, c = code;
      bool ok = true;
      for (int t = 0; t < len; ++t, c /= 4) {
        if (cell == w.goal()) ok = false;
        cell = w.step(cell, c % 4);
        (w.is_lava(cell) ? red : white) += 1;
      }
      if (ok && cell == w.goal()) brute[{white, red}] += 1;
    }
  }
  const auto classes = enumerate_goal_features(w);
  ASSERT_EQ(classes.size(), brute.size());
  for (const auto& fc : classes) {
    const std::pair<int, int> key{static_cast<int>(fc.features[0]), static_cast<int>(fc.features[1])};
    EXPECT_EQ(fc.path_count, brute.at(key));
    EXPECT_EQ(w.features_of(fc.actions), fc.features);
  }
}

TEST(LavaWorld, LayoutHasTheTradeOffsTheExperimentNeeds) {
  const GridWorld w = lava_world();
  const auto classes = enumerate_goal_features(w);
  EXPECT_GE(classes.size(), 36u);
  Matrix f(static_cast<Eigen::Index>(classes.size()), 2);
  for (std::size_t i = 0; i < classes.size(); ++i) f.row(static_cast<Eigen::Index>(i)) = classes[i].features.transpose();
  EXPECT_GE(dominance::pareto_front(SampleSet(f), Sense::kCost).size(), 4u);
  double shortest = 1e9, shortest_lava_free = 1e9;
  for (const auto& c : classes) shortest = std::min(shortest, c.features.sum());
  for (const auto& c : classes) {
    if (c.features.sum() == shortest) {
      EXPECT_GT(c.features[1], 0) << "a shortest route avoids lava";
    }
    if (c.features[1] == 0) shortest_lava_free = std::min(shortest_lava_free, c.features.sum());
  }
  EXPECT_GT(shortest_lava_free, shortest);
}

}  // namespace psd::env
