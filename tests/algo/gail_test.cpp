#include "psd/algo/gail.hpp"

#include <gtest/gtest.h>

#include "psd/algo/common/batched_rollout.hpp"
#include "psd/algo/infogail_oracle.hpp"
#include "psd/core/error.hpp"
#include "psd/io/csv.hpp"
#include "toy_env.hpp"

namespace psd::algo {

namespace {

MatrixF gaussian_cloud(Rng& rng, int n, float centre) {
  MatrixF m(n, 2);
  for (int i = 0; i < n; ++i) m.row(i) << centre + static_cast<float>(rng.normal()), static_cast<float>(rng.normal());
  return m;
}

// demonstrations of LineEnv: every action equals `action`
std::vector<env::Trajectory> line_demos(const test::LineEnv& env, int count, float action) {
  std::vector<env::Trajectory> out;
  for (int i = 0; i < count; ++i)
    out.push_back(rollout(env, static_cast<std::uint64_t>(i), [&](const float*, float* a) { a[0] = action; }));
  return out;
}

}  // namespace

TEST(Discriminator, SeparatesTwoWellSeparatedClouds) {
  Rng rng(1);
  const MatrixF policy = gaussian_cloud(rng, 256, 2.0f), expert = gaussian_cloud(rng, 256, -2.0f);
  Discriminator d(expert, {16, 16}, 1e-2, rng);
  const VectorF ones = VectorF::Ones(256);
  const double first = d.train_step(policy, ones, expert, ones);
  double last = first;
  for (int s = 0; s < 200; ++s) last = d.train_step(policy, ones, expert, ones);
  EXPECT_LT(last, 0.5 * first);
  // fresh samples: D > 1/2 (policy) on the right cloud, < 1/2 on the left
  const MatrixF p2 = gaussian_cloud(rng, 500, 2.0f), e2 = gaussian_cloud(rng, 500, -2.0f);
  EXPECT_GT((d.logits(p2).array() > 0).cast<double>().mean(), 0.95);
  EXPECT_GT((d.logits(e2).array() < 0).cast<double>().mean(), 0.95);
  // the cost log D is <= 0 and higher where the discriminator recognises the policy
  EXPECT_LE(d.costs(p2).maxCoeff(), 0.0f);
  EXPECT_GT(d.costs(p2).mean(), d.costs(e2).mean());
  // the two cost forms: log D = log sigmoid(logit), and the logit itself
  const VectorF l = d.logits(p2.topRows(5)), c = d.costs(p2.topRows(5)), logit = d.costs(p2.topRows(5), GailCost::kLogit);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(c[i], std::log(1.0 / (1.0 + std::exp(-static_cast<double>(l[i])))), 1e-5);
    EXPECT_EQ(logit[i], l[i]);
  }
}

TEST(Rail, CvarTermMatchesTheHandComputedTail) {
  // costs 1..10, alpha 0.8: VaR nu = 9 (the 0.8-quantile), CVaR = nu + E[(C - nu)+] / 0.2 = 9 + 0.1 / 0.2 = 9.5
  std::vector<double> c;
  for (int i = 1; i <= 10; ++i) c.push_back(i);
  EXPECT_NEAR(empirical_cvar(c, 0.8), 9.5, 1e-12);
  const auto r = cvar_terminal_rewards(c, 0.8, 2.0);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(r[static_cast<std::size_t>(i)], 0.0) << i;
  EXPECT_NEAR(r[9], -2.0 / 0.2 * 1.0, 1e-12);
  EXPECT_THROW(cvar_terminal_rewards(c, 1.0, 1.0), InvalidArgument);
}

TEST(Rail, CvarGradientStepLowersTheTailCost) {
  // one-step bandit, cost a^2 under N(mu, sigma^2): the CVaR term's policy gradient must shrink sigma,
  // and a step along it must lower the empirical CVaR of fresh samples
  Rng rng(7);
  GaussianMlp p(1, 1, {4}, rng, 1.0f);
  const int n = 4000;
  MatrixF obs = MatrixF::Zero(n, 1), act(n, 1);
  std::vector<double> cost(n);
  std::vector<float> z(n);
  for (int i = 0; i < n; ++i) z[static_cast<std::size_t>(i)] = static_cast<float>(rng.normal());
  auto draw = [&](const GaussianMlp& q) {
    const float mu = q.mean(obs.topRows(1))(0, 0), sd = std::exp(q.log_std()[0]);
    for (int i = 0; i < n; ++i) {
      act(i, 0) = mu + sd * z[static_cast<std::size_t>(i)];
      cost[static_cast<std::size_t>(i)] = act(i, 0) * act(i, 0);
    }
  };
  draw(p);
  const double before = empirical_cvar(cost, 0.9);
  const auto reward = cvar_terminal_rewards(cost, 0.9, 1.0);
  VectorF w(n);
  for (int i = 0; i < n; ++i) w[i] = -static_cast<float>(reward[static_cast<std::size_t>(i)]) / n;  // descent on -reward
  VectorF g = VectorF::Zero(p.num_parameters());
  p.weighted_log_prob(obs, act, w, &g);
  EXPECT_GT(g[p.num_parameters() - 1], 0.0f);  // d(-reward)/d log sigma > 0: descending shrinks sigma
  p.parameters() -= 0.05f * g / g.norm();
  draw(p);
  EXPECT_LT(empirical_cvar(cost, 0.9), before);
}

TEST(Gail, MovesThePolicyTowardsTheDemonstrationsAndResumes) {
  const test::LineEnv env(5);
  const auto demos = line_demos(env, 8, 1.0f);
  Rng rng(2);
  const GaussianMlp init(1, 1, {16, 16}, rng, 0.5f);
  GailOptions opt;
  opt.iterations = 80;
  opt.rollouts = 16;
  opt.discriminator_learning_rate = 1e-3;
  opt.ppo.policy_learning_rate = 3e-3;
  opt.seed = 5;
  const GailResult r = train_gail(env, demos, init, opt);
  const MatrixF o = MatrixF::Constant(1, 1, 0.4f);
  EXPECT_LT(std::abs(r.policy.mean(o)(0, 0) - 1.0f), 0.6f * std::abs(init.mean(o)(0, 0) - 1.0f));
  EXPECT_GT(r.log.back().pareto_avg + 1e-12, 0.0);  // defined and logged

  // stopping after 4 iterations and resuming gives the uninterrupted run
  const std::string path = ::testing::TempDir() + "gail_checkpoint.json";
  GailOptions a = opt;
  a.iterations = 4;
  a.checkpoint_every = 2;
  a.checkpoint_path = path;
  const GailResult straight = train_gail(env, demos, init, a);
  GailOptions b = a;
  b.resume_from = path;  // written after iteration 4 (the last multiple of 2)
  b.iterations = 6;
  GailOptions c = opt;
  c.iterations = 6;
  const GailResult resumed = train_gail(env, demos, init, b), uninterrupted = train_gail(env, demos, init, c);
  ASSERT_EQ(resumed.log.size(), 6u);  // four restored from the checkpoint, two run
  EXPECT_EQ(resumed.log[3].discriminator_loss, uninterrupted.log[3].discriminator_loss);
  EXPECT_EQ(resumed.log[5].pareto_avg, uninterrupted.log[5].pareto_avg);
  EXPECT_EQ(resumed.policy.parameters(), uninterrupted.policy.parameters());
  EXPECT_EQ(straight.log.size(), 4u);
  // a run shorter than its checkpoint is refused naming the file (before: the
  // four-iteration policy came back as a three-iteration run's)
  GailOptions shorter = b;
  shorter.iterations = 3;
  try {
    train_gail(env, demos, init, shorter);
    ADD_FAILURE() << "a checkpoint past the run's iterations was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gail_checkpoint.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("outside 0..3"), std::string::npos) << e.what();
  }
}

TEST(InfoGailOracle, ModesAreDrawnInProportion) {
  const std::vector<int> modes = sample_modes({0.25, 0.75}, 20000, 3);
  double first = 0;
  for (int m : modes) first += m == 0 ? 1 : 0;
  EXPECT_NEAR(first / 20000, 0.25, 0.01);  // 3.3 standard errors
  EXPECT_EQ(sample_modes({0.25, 0.75}, 50, 3), sample_modes({0.25, 0.75}, 50, 3));
  EXPECT_EQ(sample_modes({1.0, 0.0}, 100, 4), std::vector<int>(100, 0));
}

TEST(InfoGailOracle, OneGailPerLabelMixedByTheLabelsShares) {
  const test::LineEnv env(4);
  auto demos = line_demos(env, 2, -1.0f);
  for (auto& t : line_demos(env, 6, 1.0f)) demos.push_back(t);
  const std::vector<std::string> labels{"low", "low", "high", "high", "high", "high", "high", "high"};
  const ModeSplit split = split_by_mode(demos, labels);
  ASSERT_EQ(split.modes, (std::vector<std::string>{"low", "high"}));
  EXPECT_DOUBLE_EQ(split.weights[0], 0.25);
  EXPECT_DOUBLE_EQ(split.weights[1], 0.75);
  EXPECT_THROW(split_by_mode(demos, {"a"}), InvalidArgument);

  OracleInfoGailOptions opt;
  opt.bc.iterations = 300;
  opt.bc.hidden = {16};
  opt.gail.iterations = 3;
  opt.gail.rollouts = 8;
  opt.jobs = 2;
  const OracleInfoGailResult r = train_infogail_oracle(env, demos, labels, opt);
  ASSERT_EQ(r.runs.size(), 2u);
  EXPECT_EQ(r.mixture.weights, split.weights);
  // each mode's policy imitates its own demonstrations
  const MatrixF o = MatrixF::Constant(1, 1, 0.25f);
  EXPECT_LT(r.mixture.policies[0].mean(o)(0, 0), 0.0f);
  EXPECT_GT(r.mixture.policies[1].mean(o)(0, 0), 0.0f);
  // a mixture episode is the episode of its mode's policy under the same seeds
  RolloutBatchOptions ro;
  ro.count = 400;
  ro.seed = 9;
  std::vector<int> modes;
  const auto mixed = collect_mixture_rollouts(env, r.mixture, ro, &modes);
  double low = 0;
  for (int m : modes) low += m == 0 ? 1 : 0;
  EXPECT_NEAR(low / 400, 0.25, 0.07);
  const auto all_high = collect_rollouts(env, r.mixture.policies[1], ro);
  for (std::size_t i = 0; i < mixed.size(); ++i)
    if (modes[i] == 1) {
      EXPECT_EQ(mixed[i].actions, all_high[i].actions) << i;
    }
  // the mixture file round-trips
  const ModeMixture back = ModeMixture::from_json(r.mixture.to_json());
  EXPECT_EQ(back.modes, r.mixture.modes);
  EXPECT_EQ(back.policies[1].parameters(), r.mixture.policies[1].parameters());
  EXPECT_THROW(ModeMixture::from_json("{\"format\": \"psd-mode-mixture-1\", \"modes\": [\"a\"], \"weights\": [0.5], \"policies\": []}"),
               InvalidArgument);
}

}  // namespace psd::algo
