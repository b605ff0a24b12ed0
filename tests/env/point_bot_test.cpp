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
  EXPECT_EQ(f[0], 0);  // not in an obstacle
  EXPECT_EQ(f[1], 2);
  EXPECT_NEAR(f[2], std::hypot(-170, -130) + std::hypot(-169, -129), 1e-9);
  EXPECT_TRUE(bot.in_obstacle(-100, -80));
  EXPECT_FALSE(bot.in_obstacle(-100, -130));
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
