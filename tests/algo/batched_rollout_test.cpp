// Batched rollouts: episode i is the same episode however many run at once
// (up to float rounding), and the same options give the same numbers.
#include "psd/algo/common/batched_rollout.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "psd/core/error.hpp"
#include "psd/env/point_bot.hpp"

namespace psd::algo {

namespace {
void expect_same_episode(const env::Trajectory& a, const env::Trajectory& b, std::size_t i) {
  ASSERT_EQ(a.steps, b.steps) << i;
  ASSERT_EQ(a.actions.size(), b.actions.size()) << i;
  for (std::size_t k = 0; k < a.actions.size(); ++k) EXPECT_NEAR(a.actions[k], b.actions[k], 1e-5) << i << " " << k;
  EXPECT_LE((a.features - b.features).cwiseAbs().maxCoeff(), 1e-6 * (1 + a.features.cwiseAbs().maxCoeff())) << i;
}
}  // namespace

TEST(BatchedRollout, EpisodesAreTheSameWhateverTheBlockSize) {
  const env::PointBot bot;
  Rng rng(3);
  const GaussianMlp policy(4, 2, {16, 16}, rng, 0.5f);
  RolloutBatchOptions o;
  o.count = 23;
  o.seed = 11;
  const auto all = collect_rollouts(bot, policy, o);
  const auto again = collect_rollouts(bot, policy, o);
  ASSERT_EQ(all.size(), 23u);
  for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(all[i].actions, again[i].actions) << i;  // bit for bit
  o.max_live = 5;  // five blocks, the last one partial
  const auto blocks = collect_rollouts(bot, policy, o);
  for (std::size_t i = 0; i < all.size(); ++i) expect_same_episode(all[i], blocks[i], i);
  // episode 7 alone, through the episode list, is the same episode
  o.episodes = {7};
  const auto one = collect_rollouts(bot, policy, o);
  expect_same_episode(one[0], all[7], 7);
  EXPECT_GT(std::abs(all[6].actions[0] - all[7].actions[0]), 1e-3);  // and not another one
  o.max_live = 0;
  EXPECT_THROW(collect_rollouts(bot, policy, o), InvalidArgument);
}

}  // namespace psd::algo
