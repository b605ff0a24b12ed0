// One Algorithm 1 iteration on Point Bot, by phase: 30 rollouts of 100 steps
// through the 4 x 64 tanh policy, the regularised matching against the 10
// demonstrations (also with 240 rollouts, the data-parallel runs of
// docs/scaling.md), and the REINFORCE update (the per-iteration time in
// docs/performance.md).
#include <benchmark/benchmark.h>

#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/common/batched_rollout.hpp"
#include "psd/algo/common/psd_signal.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/dominance/subdominance.hpp"
#include "psd/env/pointbot_demonstrator.hpp"
#include "psd/ot/exact.hpp"
#include "psd/ot/quadratic.hpp"

namespace {

struct Setup {
  psd::env::PointBot bot;
  psd::SampleSet demos;
  psd::algo::GaussianMlp policy;
};

const Setup& setup() {
  static const Setup s = [] {
    psd::env::PointBot bot;
    std::vector<psd::env::Trajectory> demos;
    for (auto& d : psd::env::pointbot_demonstrations(bot, 7, false)) demos.push_back(d.trajectory);
    psd::Rng rng(0);
    // an untrained policy: its episodes run the full 100 steps (the worst case)
    psd::algo::GaussianMlp policy(4, 2, {64, 64, 64, 64}, rng);
    return Setup{bot, psd::env::feature_set(bot, demos), policy};
  }();
  return s;
}

psd::algo::RolloutBatchOptions batch(std::uint64_t seed, int count = 30) {
  psd::algo::RolloutBatchOptions o;
  o.count = count;
  o.seed = seed;
  o.record_positions = false;
  return o;
}

void BM_PsdRollouts(benchmark::State& state) {
  const Setup& s = setup();
  std::uint64_t seed = 0;
  long steps = 0;
  for (auto _ : state) {
    const auto r = psd::algo::collect_rollouts(s.bot, s.policy, batch(seed++));
    steps = 0;
    for (const auto& t : r) steps += t.steps;
    benchmark::ClobberMemory();
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_PsdRollouts)->Unit(benchmark::kMillisecond);

// range(0): 0 quadratic (lambda = 0.001, Algorithm 1's), 1 exact; range(1): rollouts
void BM_PsdMatching(benchmark::State& state) {
  const Setup& s = setup();
  const auto r = psd::algo::collect_rollouts(s.bot, s.policy, batch(1, static_cast<int>(state.range(1))));
  const psd::SampleSet samples = psd::env::feature_set(s.bot, r);
  const psd::Vector alpha = psd::algo::standardized_feature_scale(s.demos) / 3.0;
  const bool exact = state.range(0) == 1;
  long iterations = 0;
  for (auto _ : state) {
    const psd::Matrix cost = psd::dominance::subdominance_matrix(samples, s.demos, alpha, 1e-3, psd::Sense::kCost);
    const auto m = exact ? psd::ot::solve_exact(samples.weights(), s.demos.weights(), cost)
                         : psd::ot::solve_quadratic(samples.weights(), s.demos.weights(), cost, {.lambda = 1e-3});
    const psd::Vector a = psd::algo::psd_signal(m.plan, cost, psd::algo::PsdSignal::kDemoNormalization);
    iterations = m.iterations;
    benchmark::ClobberMemory();
  }
  state.counters["iterations"] = static_cast<double>(iterations);
  state.SetLabel(exact ? "exact" : "quadratic lambda=1e-3");
}
BENCHMARK(BM_PsdMatching)->Args({0, 30})->Args({1, 30})->Args({0, 240})->Args({1, 240})->Unit(benchmark::kMillisecond);

void BM_PsdUpdate(benchmark::State& state) {
  const Setup& s = setup();
  const auto r = psd::algo::collect_rollouts(s.bot, s.policy, batch(1));
  psd::algo::GaussianMlp policy = s.policy;
  psd::algo::Adam adam(policy.num_parameters(), 3e-4);
  std::vector<double> w(r.size(), 0.01);
  psd::algo::MatrixF obs, act;
  psd::algo::VectorF weights, grad(policy.num_parameters());
  psd::algo::MlpWorkspace ws;
  for (auto _ : state) {
    psd::algo::stack_steps(r, w, 4, 2, obs, act, weights);
    grad.setZero();
    policy.weighted_log_prob(obs, act, weights, &grad, &ws);
    adam.step(policy.parameters(), grad);
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_PsdUpdate)->Unit(benchmark::kMillisecond);

}  // namespace
