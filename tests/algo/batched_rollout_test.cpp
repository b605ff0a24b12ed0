// Batched rollouts: episode i is the same episode, bit for bit, however many
// run at once and wherever it sits in the batch (what data-parallel
// Algorithm 1 relies on), and the same options give the same numbers.
#include "psd/algo/common/batched_rollout.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "psd/core/error.hpp"
#include "psd/env/point_bot.hpp"

namespace psd::algo {

namespace {
void expect_same_episode(const env::Trajectory& a, const env::Trajectory& b, std::size_t i) {
  ASSERT_EQ(a.steps, b.steps) << i;
  EXPECT_EQ(a.actions, b.actions) << i;  // bit for bit
  EXPECT_EQ(a.features, b.features) << i;
}
}  // namespace

TEST(BatchedRollout, EpisodesAreTheSameWhateverTheBlockSize) {
  // hidden widths that fill whole vector registers, and widths that do not
  for (const std::vector<int>& hidden : {std::vector<int>{16, 16}, std::vector<int>{64, 64, 64, 64}, std::vector<int>{13, 7}}) {
  const env::PointBot bot;
  Rng rng(3);
  const GaussianMlp policy(4, 2, hidden, rng, 0.5f);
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
  // a rank's share of the episodes, as data-parallel Algorithm 1 collects it
  o.episodes = {12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22};
  o.max_live = 64;
  const auto share = collect_rollouts(bot, policy, o);
  for (std::size_t i = 0; i < share.size(); ++i) expect_same_episode(share[i], all[12 + i], 12 + i);
  o.max_live = 0;
  EXPECT_THROW(collect_rollouts(bot, policy, o), InvalidArgument);
  }
}

TEST(StackSteps, ATrajectoryNarrowerOrWiderThanTheSpacesIsRefusedNotReadPastItsEnd) {
  env::Trajectory t;
  t.steps = 3;
  t.observations.assign(3 * 4, 0.5f);
  t.actions.assign(3 * 2, 0.1f);
  MatrixF obs, act;
  VectorF w;
  stack_steps({t}, {1.0}, 4, 2, obs, act, w);
  EXPECT_EQ(obs.rows(), 3);
  EXPECT_EQ(obs(2, 3), 0.5f);
  // demonstrations with two observation columns for an environment of four: refused, naming the trajectory and the sizes
  env::Trajectory narrow = t;
  narrow.observations.assign(3 * 2, 0.5f);
  try {
    stack_steps({t, narrow}, {1.0, 1.0}, 4, 2, obs, act, w);
    ADD_FAILURE() << "a narrow trajectory was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory 1: 3 steps with 6 observation values"), std::string::npos) << e.what();
  }
  env::Trajectory wide = t;
  wide.actions.assign(3 * 3, 0.1f);
  EXPECT_THROW(stack_steps({wide}, {1.0}, 4, 2, obs, act, w), InvalidArgument);
  EXPECT_THROW(stack_steps({t}, {1.0, 1.0}, 4, 2, obs, act, w), InvalidArgument);
}

}  // namespace psd::algo
