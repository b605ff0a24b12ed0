// SAC on the Eigen layers: the three losses' gradients against central
// differences, actor files, and learning on a one-dimensional task.
#include "psd/algo/sac.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numeric>
#include <string>

#include <unistd.h>

#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "toy_env.hpp"

namespace psd::algo {

namespace {

MatrixF random_matrix(Rng& rng, int rows, int cols, double scale = 1.0) {
  MatrixF m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = static_cast<float>(scale * rng.normal());
  return m;
}

// a small batch: 3 observations, 2 actions in (-1, 1), 6 transitions, one terminal
SacBatch random_batch(Rng& rng) {
  SacBatch b{random_matrix(rng, 6, 3), random_matrix(rng, 6, 2, 0.5), random_matrix(rng, 6, 3), random_matrix(rng, 6, 2),
             VectorF(6), VectorF::Zero(6)};
  b.actions = b.actions.array().tanh();
  for (int i = 0; i < 6; ++i) b.rewards[i] = static_cast<float>(rng.normal());
  b.done[2] = 1;
  return b;
}

// Directional derivatives of loss(parameters) along random directions against
// the analytic gradient; h is large enough for float and small enough that
// ReLU kinks are rarely crossed (fixed seeds: the check is deterministic).
template <class Loss>
void expect_gradient_matches(VectorF& params, const VectorF& grad, const Loss& loss, const char* what) {
  Rng rng(11);
  const VectorF saved = params;
  for (int trial = 0; trial < 6; ++trial) {
    VectorF d(params.size());
    for (Eigen::Index i = 0; i < d.size(); ++i) d[i] = static_cast<float>(rng.normal());
    d /= d.norm();
    const float h = 2e-3f;
    params = saved + h * d;
    const double plus = loss();
    params = saved - h * d;
    const double minus = loss();
    params = saved;
    const double numeric = (plus - minus) / (2 * h), analytic = grad.cast<double>().dot(d.cast<double>());
    EXPECT_NEAR(analytic, numeric, 2e-3 + 1e-2 * std::abs(numeric)) << what << ", direction " << trial;
  }
}

SacNetworks small_networks(std::uint64_t seed) {
  Rng rng(seed);
  SacNetworks n = make_sac_networks(3, 2, 16, rng);
  // targets apart from the online critics, and a temperature that is not 1
  Rng other(seed + 100);
  n.q1_target = Mlp(mlp_sizes(5, {16, 16}, 1), other, Activation::kRelu);
  n.q2_target = Mlp(mlp_sizes(5, {16, 16}, 1), other, Activation::kRelu);
  n.log_alpha = -0.7f;
  return n;
}

}  // namespace

TEST(Sac, CriticLossGradientMatchesCentralDifferences) {
  SacNetworks n = small_networks(1);
  Rng rng(2);
  const SacBatch b = random_batch(rng);
  const MatrixF next_noise = random_matrix(rng, 6, 2);
  VectorF g1 = VectorF::Zero(n.q1.num_parameters()), g2 = VectorF::Zero(n.q2.num_parameters());
  const double loss = sac_critic_loss(n, b, next_noise, 0.9, &g1, &g2);
  EXPECT_GT(loss, 0);
  EXPECT_GT(g1.norm(), 0);
  const auto value = [&] { return sac_critic_loss(n, b, next_noise, 0.9, nullptr, nullptr); };
  expect_gradient_matches(n.q1.parameters(), g1, value, "critic 1");
  expect_gradient_matches(n.q2.parameters(), g2, value, "critic 2");
}

TEST(Sac, CriticBackupHandComputedForOneTerminalTransition) {
  // a terminal transition's target is its reward: with Q1 = Q2 = q the loss is 2 (q - r)^2
  SacNetworks n = small_networks(3);
  n.q2 = n.q1;
  Rng rng(4);
  SacBatch b = random_batch(rng);
  for (auto* m : {&b.observations, &b.actions, &b.next_observations, &b.noise}) *m = m->topRows(1).eval();
  b.rewards = VectorF::Constant(1, 0.25f);
  b.done = VectorF::Ones(1);
  MatrixF qin(1, 5);
  qin << b.observations, b.actions;
  const double q = n.q1.predict(qin)(0, 0);
  EXPECT_NEAR(sac_critic_loss(n, b, MatrixF::Zero(1, 2), 0.99, nullptr, nullptr), 2 * (q - 0.25) * (q - 0.25), 1e-5);
}

TEST(Sac, ActorLossGradientMatchesCentralDifferences) {
  SacNetworks n = small_networks(5);
  Rng rng(6);
  const SacBatch b = random_batch(rng);
  VectorF g = VectorF::Zero(n.actor.parameters().size());
  sac_actor_loss(n, b, &g);
  EXPECT_GT(g.norm(), 0);
  expect_gradient_matches(n.actor.parameters(), g, [&] { return sac_actor_loss(n, b, nullptr); }, "actor");
}

TEST(Sac, ActorLogProbabilityHandComputedForOneDimension) {
  // with zero weights the head is zero: mean 0, log std 0, so u = noise and
  // log pi = log N(u; 0, 1) - log(1 - tanh(u)^2); the loss is alpha log pi - min Q
  Rng rng(7);
  SacNetworks n = make_sac_networks(1, 1, 4, rng);
  n.actor.parameters().setZero();
  n.q1.parameters().setZero();
  n.q2.parameters().setZero();
  n.log_alpha = std::log(0.5f);
  SacBatch b{MatrixF::Constant(1, 1, 0.3f), MatrixF::Zero(1, 1), MatrixF::Zero(1, 1), MatrixF::Constant(1, 1, 0.8f),
             VectorF::Zero(1), VectorF::Zero(1)};
  const double u = 0.8, logp = -0.5 * u * u - 0.5 * std::log(2 * M_PI) - std::log(1 - std::tanh(u) * std::tanh(u));
  EXPECT_NEAR(sac_actor_loss(n, b, nullptr), 0.5 * logp, 1e-5);
  double derivative = 0;
  EXPECT_NEAR(sac_temperature_loss(n, b, -1.0, &derivative), -std::log(0.5) * (logp - 1.0), 1e-5);
  EXPECT_NEAR(derivative, -(logp - 1.0), 1e-5);
}

TEST(Sac, TemperatureLossDerivativeMatchesCentralDifferences) {
  SacNetworks n = small_networks(8);
  Rng rng(9);
  const SacBatch b = random_batch(rng);
  double derivative = 0;
  sac_temperature_loss(n, b, -2.0, &derivative);
  const float h = 1e-2f, la = n.log_alpha;
  n.log_alpha = la + h;
  const double plus = sac_temperature_loss(n, b, -2.0, nullptr);
  n.log_alpha = la - h;
  const double minus = sac_temperature_loss(n, b, -2.0, nullptr);
  EXPECT_NEAR(derivative, (plus - minus) / (2 * h), 1e-3 * (1 + std::abs(derivative)));
}

TEST(SacActor, JsonRoundTripGivesIdenticalActionsAndBadFilesAreInputErrors) {
  Rng rng(10);
  const SacActor a(3, 2, 8, rng);
  const auto path = (std::filesystem::temp_directory_path() / "psd_sac_actor.json").string();
  a.save(path);
  const SacActor b = SacActor::load(path);
  EXPECT_EQ(a.parameters(), b.parameters());
  const float obs[3] = {0.1f, -0.4f, 2.0f};
  float x[2], y[2];
  a.act(obs, x);
  b.act(obs, y);
  EXPECT_EQ(x[0], y[0]);
  EXPECT_EQ(x[1], y[1]);
  EXPECT_LE(std::abs(x[0]), 1.0f);
  write_file_atomic(path, "{\"format\": \"psd-sac-actor-1\", \"layer_sizes\": [3, 8, 3]}");
  EXPECT_THROW(SacActor::load(path), InputError);
  EXPECT_THROW(SacActor::load(path + ".missing"), InputError);
}

TEST(Sac, ImprovesTheReturnOnAOneDimensionalTask) {
  const test::ReachHalf toy;
  SacOptions o;
  o.total_steps = 1600;
  o.start_steps = 200;
  o.update_after = 200;
  o.hidden = 32;
  o.batch_size = 64;
  o.learning_rate = 3e-3;
  o.seed = 1;
  o.jobs = 2;
  const auto r = train_sac(toy, [](const float*, const float*, const double* f) { return -f[0]; }, o);
  ASSERT_GE(r.episode_returns.size(), 20u);
  const double first = std::accumulate(r.episode_returns.begin(), r.episode_returns.begin() + 5, 0.0) / 5;
  const double last = std::accumulate(r.episode_returns.end() - 5, r.episode_returns.end(), 0.0) / 5;
  EXPECT_GT(last, first + 2.0) << "first " << first << " last " << last;
  // the same seed gives the same actor, whatever the thread count
  o.jobs = o.jobs == 1 ? 2 : 1;
  const auto again = train_sac(toy, [](const float*, const float*, const double* f) { return -f[0]; }, o);
  EXPECT_EQ(r.actor.parameters(), again.actor.parameters());
}

namespace {

// a short run on the toy task whose replay ring wraps (capacity 300 of 900
// steps), with evaluations, checkpoints every 150 steps at episode ends
SacOptions resumable_options(const std::string& checkpoint) {
  SacOptions o;
  o.total_steps = 900;
  o.start_steps = 100;
  o.update_after = 100;
  o.hidden = 16;
  o.batch_size = 32;
  o.buffer_size = 300;
  o.learning_rate = 3e-3;
  o.eval_every = 200;
  o.eval_episodes = 2;
  o.seed = 5;
  o.jobs = 1;
  o.checkpoint_every = 150;
  o.checkpoint_path = checkpoint;
  return o;
}

double toy_reward(const float*, const float*, const double* f) { return -f[0]; }

struct Interrupted {};

}  // namespace

TEST(Sac, InterruptedAndResumedGivesTheSameExpertByteForByte) {
  const test::ReachHalf toy;
  const auto dir = std::filesystem::temp_directory_path() / ("psd_sac_resume_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string whole = (dir / "whole.json").string(), cut = (dir / "cut.json").string();
  const SacResult straight = train_sac(toy, toy_reward, resumable_options(whole));

  // stopped at step 500 (the progress report there throws): the last checkpoint is at step 460
  SacOptions o = resumable_options(cut);
  EXPECT_THROW(train_sac(toy, toy_reward, o, [](const SacProgress& p) { if (p.step == 500) throw Interrupted{}; }), Interrupted);
  const std::string at_stop = read_file(cut);
  EXPECT_NE(at_stop.find("\"step\":460"), std::string::npos) << "the checkpoint is not the one at step 460";
  o.resume_from = cut;
  o.jobs = 2;  // the thread count may change across a resume
  const SacResult resumed = train_sac(toy, toy_reward, o);
  EXPECT_EQ(resumed.actor.to_json(), straight.actor.to_json());
  EXPECT_EQ(resumed.episode_returns, straight.episode_returns);
  EXPECT_EQ(resumed.eval_returns, straight.eval_returns);
  EXPECT_EQ(resumed.best_step, straight.best_step);
  EXPECT_EQ(resumed.alpha, straight.alpha);
  // the final checkpoints agree byte for byte: replay ring, RNG, optimisers and targets included
  EXPECT_EQ(read_file(cut), read_file(whole));

  // resuming from the final checkpoint trains nothing and returns the same expert
  const SacResult again = train_sac(toy, toy_reward, o, [](const SacProgress&) { ADD_FAILURE() << "a step ran"; });
  EXPECT_EQ(again.actor.to_json(), straight.actor.to_json());
  EXPECT_EQ(again.eval_returns, straight.eval_returns);

  // another setting, a truncated file, a cursor past the ring: InputError naming the file, nothing trained
  SacOptions other = o;
  other.learning_rate = 1e-3;
  try {
    train_sac(toy, toy_reward, other);
    ADD_FAILURE() << "a checkpoint of other options was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("learning_rate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
  }
  write_file_atomic(cut, at_stop.substr(0, at_stop.size() / 2));
  EXPECT_THROW(train_sac(toy, toy_reward, o), InputError);
  std::string past = at_stop;
  past.replace(past.find("\"head\":"), 8, "\"head\":9");  // head 9xx >= capacity 300
  write_file_atomic(cut, past);
  EXPECT_THROW(train_sac(toy, toy_reward, o), InputError);
  std::filesystem::remove_all(dir);
}

TEST(SacOptions, ValidateNamesTheConstraint) {
  SacOptions o;
  o.update_after = o.total_steps + 1;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o = SacOptions{};
  o.polyak = 1;
  EXPECT_THROW(o.validate(), InvalidArgument);
  o = SacOptions{};
  o.checkpoint_every = 100;  // without a path
  EXPECT_THROW(o.validate(), InvalidArgument);
}

}  // namespace psd::algo
