#include <gtest/gtest.h>

#include "psd/algo/bayesian_irl.hpp"
#include "psd/algo/broil.hpp"
#include "psd/algo/lpal.hpp"
#include "psd/algo/maxent_irl.hpp"

namespace psd::algo {

namespace {
env::GridWorld tiny() { return env::GridWorld({"S.L", "L..", "..G"}, 6); }
SampleSet demos_of(const env::GridWorld& w, const std::vector<std::string>& paths) {
  Matrix f(static_cast<Eigen::Index>(paths.size()), 2);
  for (std::size_t i = 0; i < paths.size(); ++i) f.row(static_cast<Eigen::Index>(i)) = w.features_of(paths[i]).transpose();
  return SampleSet(f, {}, env::GridWorld::feature_names(), {}, paths);
}
}  // namespace

TEST(MaxEntIrl, MatchesTheDemonstrationFeatureExpectation) {
  const auto w = tiny();
  const SampleSet demos = demos_of(w, {"RDRD", "DDRR", "RDLDRR"});
  const auto r = fit_maxent_irl(env::enumerate_goal_features(w), demos);
  ASSERT_TRUE(r.converged);
  const Vector model = r.imitator.features().transpose() * r.imitator.weights();
  const Vector target = demos.features().transpose() * demos.weights();
  EXPECT_NEAR((model - target).cwiseAbs().maxCoeff(), 0.0, 1e-7);
  EXPECT_NEAR(r.imitator.weights().sum(), 1.0, 1e-12);
}

TEST(Lpal, OptimumEqualsTheBestMixtureOfEnumeratedPaths) {
  const auto w = tiny();
  const SampleSet demos = demos_of(w, {"RRDD", "URDRD"});
  const Vector mu_e = demos.features().transpose() * demos.weights();
  const auto r = fit_lpal(w, demos);
  ASSERT_TRUE(r.optimal);
  // brute force: the best mixture of two goal-reaching feature vectors (enough for K = 2)
  const auto classes = env::enumerate_goal_features(w);
  double best = -1e9;
  for (const auto& p : classes)
    for (const auto& q : classes)
      for (int s = 0; s <= 1000; ++s) {
        const double t = s / 1000.0;
        const Vector mu = t * p.features + (1 - t) * q.features;
        best = std::max(best, (mu_e - mu).minCoeff());
      }
  EXPECT_NEAR(r.margin, best, 2e-3);
  EXPECT_GE(r.margin + 1e-9, best);
  EXPECT_NEAR(r.imitator.reach_probability, 1.0, 1e-9);
  const Vector mu = r.imitator.trajectories.features().transpose() * r.imitator.trajectories.weights();
  EXPECT_NEAR((mu - r.expected_features).cwiseAbs().maxCoeff(), 0.0, 1e-7);
}

TEST(Broil, LambdaOneIsTheExpectedReturnOptimum) {
  const auto w = tiny();
  const SampleSet demos = demos_of(w, {"RRDD", "URDRD"});
  Matrix posterior(3, 2);
  posterior << 0.9, 0.1, 0.5, 0.5, 0.2, 0.8;
  const auto r = fit_broil(w, posterior, demos, {.lambda = 1.0, .alpha = 0.95});
  ASSERT_TRUE(r.optimal);
  const Vector mean_theta = posterior.colwise().mean().transpose();
  double best = -1e9;  // the best return over goal-reaching paths
  for (const auto& c : env::enumerate_goal_features(w)) best = std::max(best, -mean_theta.dot(c.features));
  EXPECT_NEAR(r.objective, best, 1e-9);
  const Vector mu = r.imitator.trajectories.features().transpose() * r.imitator.trajectories.weights();
  EXPECT_NEAR(-mean_theta.dot(mu), best, 1e-9);
}

TEST(BayesianIrl, PosteriorFavoursTheWeightsThatExplainTheDemonstrations) {
  const auto w = env::GridWorld({"S..", "LL.", "..G"}, 8);
  // demonstrations that always walk around the lava: red must be expensive
  const SampleSet demos = demos_of(w, {"RRDD", "RRDD", "RRDD"});
  const Matrix samples = sample_reward_posterior(w, demos.ids(), {.seed = 3});
  EXPECT_EQ(samples.rows(), (2000 - 500 + 4) / 5);
  EXPECT_LT(samples.col(0).mean(), 0.5);  // weight on white below weight on red
  const Matrix again = sample_reward_posterior(w, demos.ids(), {.seed = 3});
  EXPECT_EQ(samples, again);  // seeded
}

}  // namespace psd::algo
