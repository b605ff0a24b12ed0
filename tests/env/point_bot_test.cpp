#include "psd/env/point_bot.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "psd/core/error.hpp"
#include "psd/env/pointbot_demonstrator.hpp"
#include "psd/env/trajectory.hpp"

namespace psd::env {

TEST(Trajectory, NonFiniteRolloutFeaturesAreANumericalErrorNotAnInputError) {
  // a diverged policy used to surface as the SampleSet's InvalidArgument,
  // which the CLI reports as bad input (exit 2)
  const PointBot bot{PointBotSpec{}};
  std::vector<Trajectory> rollouts(2);
  rollouts[0].features = Vector::Zero(static_cast<Eigen::Index>(bot.feature_names().size()));
  rollouts[1].features = Vector::Constant(static_cast<Eigen::Index>(bot.feature_names().size()), std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(feature_set(bot, rollouts), NumericalError);
  rollouts[1].features = Vector::Ones(static_cast<Eigen::Index>(bot.feature_names().size()));
  EXPECT_EQ(feature_set(bot, rollouts).size(), 2);
}

TEST(PointBot, DynamicsMatchHandComputedSteps) {
  PointBotSpec spec;
  spec.noise = 0;
  spec.start_jitter = 0;
  const PointBot bot(spec);
  auto state = bot.new_state();
  float obs[4];
  double f[3] = {0, 0, 0};
  bot.reset(*state, 1, obs);
  EXPECT_FLOAT_EQ(obs[0], -1.7f);  // x / 100
  const float push[2] = {1.0f, 5.0f};  // fy is clipped to max_force 1
  bot.step(*state, push, obs, f);
  // x' = x + vx = -170; vx' = 0.8 * 0 + 1 = 1
  double xy[2];
  bot.position(*state, xy);
  EXPECT_DOUBLE_EQ(xy[0], -170);
  EXPECT_FLOAT_EQ(obs[1], 0.01f);
  EXPECT_FLOAT_EQ(obs[3], 0.01f);
  bot.step(*state, push, obs, f);
  bot.position(*state, xy);
  EXPECT_DOUBLE_EQ(xy[0], -169);  // moved by the previous velocity
  EXPECT_NEAR(obs[1] * 100, 0.8 * 1 + 1, 1e-5);
  // pre-step features (PG-BROIL's): each step counts the state it starts from, white starting at 1
  EXPECT_EQ(f[0], 0);  // not in an obstacle
  EXPECT_EQ(f[1], 3);
  EXPECT_NEAR(f[2], 2 * std::hypot(-170, -130), 1e-9);
  EXPECT_TRUE(bot.in_obstacle(-100, -80));
  EXPECT_FALSE(bot.in_obstacle(-100, -130));
  // post-step: the states the steps end in, from 0
  spec.pre_step_features = false;
  const PointBot post(spec);
  double g[3] = {0, 0, 0};
  post.reset(*state, 1, obs);
  post.step(*state, push, obs, g);
  post.step(*state, push, obs, g);
  EXPECT_EQ(g[1], 2);
  EXPECT_NEAR(g[2], std::hypot(-170, -130) + std::hypot(-169, -129), 1e-9);
}

// PG-BROIL's goal test is on the whole state: at the goal position but moving is not there yet
TEST(PointBot, GoalTestOnTheStateOrThePosition) {
  PointBotSpec spec;
  spec.noise = 0;
  spec.start_jitter = 0;
  spec.start_x = 0;
  spec.start_y = 0;
  spec.goal_threshold = 1;
  const float push[2] = {1.0f, 1.0f};  // velocity (1, 1) after one step, at (0, 0): 4-D norm sqrt 2 > 1
  float obs[4];
  double f[3] = {0, 0, 0};
  const PointBot state_test(spec);
  auto s = state_test.new_state();
  state_test.reset(*s, 1, obs);
  EXPECT_FALSE(state_test.step(*s, push, obs, f).terminated);
  spec.goal_on_state = false;
  const PointBot position_test(spec);
  position_test.reset(*s, 1, obs);
  EXPECT_TRUE(position_test.step(*s, push, obs, f).terminated);
}

// the start: Gaussian in all four components (PG-BROIL's reset), or uniform on the position at rest
TEST(PointBot, StartIsGaussianInTheStateOrUniformAtRest) {
  PointBotSpec spec;
  const PointBot gaussian(spec);
  spec.gaussian_start = false;
  const PointBot uniform(spec);
  float obs[4];
  double moving = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    auto s = gaussian.new_state();
    gaussian.reset(*s, seed, obs);
    moving += std::abs(obs[1]) + std::abs(obs[3]);
    auto u = uniform.new_state();
    uniform.reset(*u, seed, obs);
    EXPECT_EQ(obs[1], 0.0f);
    EXPECT_EQ(obs[3], 0.0f);
    EXPECT_LE(std::abs(obs[0] * 100 + 170), 1.0 + 1e-4);
  }
  EXPECT_GT(moving, 0.1);  // the Gaussian start's velocities are not all zero
}

TEST(PointBot, DemonstratorRoutesHaveTheirModes) {
  const PointBot bot;
  const auto demos = pointbot_demonstrations(bot, 7, false);
  ASSERT_EQ(demos.size(), 10u);
  for (const auto& d : demos) {
    EXPECT_TRUE(d.trajectory.terminated) << d.route;
    if (d.route == "avoid") {
      EXPECT_EQ(d.trajectory.features[0], 0) << "avoiding demos stay out of gray";
    }
    if (d.route == "straight") {
      EXPECT_GT(d.trajectory.features[0], 10) << "straight demos cross both obstacles";
    }
  }
  // seeded: the same seed gives the same demonstrations
  const auto again = pointbot_demonstrations(bot, 7, false);
  EXPECT_EQ(again[3].trajectory.features, demos[3].trajectory.features);
}

}  // namespace psd::env
