#include "psd/algo/ppo.hpp"

#include <gtest/gtest.h>

#include "toy_env.hpp"

namespace psd::algo {

TEST(Ppo, GaeMatchesTheHandComputedRecursion) {
  // r = (1, 0, 2), V = (0.5, 1, -1), gamma 0.9, lambda 0.5:
  // delta_2 = 2 - (-1) = 3;  delta_1 = 0 + 0.9 (-1) - 1 = -1.9;  delta_0 = 1 + 0.9 (1) - 0.5 = 1.4
  // A_2 = 3;  A_1 = -1.9 + 0.45 * 3 = -0.55;  A_0 = 1.4 + 0.45 (-0.55) = 1.1525
  // G_2 = 2;  G_1 = 0 + 0.9 * 2 = 1.8;  G_0 = 1 + 0.9 * 1.8 = 2.62
  const float r[3] = {1, 0, 2}, v[3] = {0.5f, 1, -1};
  float a[3], g[3];
  gae_advantages(r, v, 3, 0.9, 0.5, a, g);
  EXPECT_NEAR(a[2], 3.0, 1e-6);
  EXPECT_NEAR(a[1], -0.55, 1e-6);
  EXPECT_NEAR(a[0], 1.1525, 1e-6);
  EXPECT_NEAR(g[0], 2.62, 1e-6);
  EXPECT_NEAR(g[1], 1.8, 1e-6);
}

TEST(Ppo, ImprovesTheReturnOnAOneDimensionalTask) {
  // reward -(a - 1)^2 per step: the policy mean must move from about 0 towards 1
  const test::LineEnv env(5);
  Rng rng(11);
  const GaussianMlp initial(1, 1, {16, 16}, rng, 0.5f);
  const StepRewardFunction reward = [](const std::vector<env::Trajectory>& rollouts, std::vector<VectorF>& rewards) {
    for (std::size_t i = 0; i < rollouts.size(); ++i) {
      rewards[i].resize(rollouts[i].steps);
      for (int t = 0; t < rollouts[i].steps; ++t) rewards[i][t] = -std::pow(rollouts[i].actions[t] - 1.0f, 2.0f);
    }
  };
  PpoTrainOptions opt;
  opt.iterations = 15;
  opt.rollouts = 32;
  opt.ppo.policy_learning_rate = 3e-3;
  opt.seed = 3;
  const PpoTrainResult r = train_ppo(env, initial, reward, opt);
  ASSERT_EQ(r.log.size(), 15u);
  const MatrixF obs = MatrixF::Constant(1, 1, 0.4f);
  const float before = std::abs(initial.mean(obs)(0, 0) - 1.0f), after = std::abs(r.policy.mean(obs)(0, 0) - 1.0f);
  EXPECT_LT(after, 0.5f * before) << "before " << before << " after " << after;
  EXPECT_GT(r.log.back().mean_return, r.log.front().mean_return + 1.0);
  for (const auto& s : r.log) EXPECT_GE(s.policy_steps, 1);
}

}  // namespace psd::algo
