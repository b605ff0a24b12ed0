// SAC's gradient step on the Reacher's sizes (10 observations, 2 actions,
// batch 256), by hidden width and thread count: 1000 environment steps with
// one update each after 500 random ones (eval off), reported per update.
#include <benchmark/benchmark.h>

#include <algorithm>
#include "psd/algo/sac.hpp"

namespace {

// The Reacher's sizes without MuJoCo: 10 observations, 2 actions, 50 steps.
class Sized : public psd::env::Environment {
 public:
  std::string name() const override { return "sized"; }
  int observation_size() const override { return 10; }
  int action_size() const override { return 2; }
  int max_steps() const override { return 50; }
  std::vector<std::string> feature_names() const override { return {"a"}; }
  std::unique_ptr<psd::env::EnvState> new_state() const override { return std::make_unique<psd::env::EnvState>(); }
  void reset(psd::env::EnvState& s, std::uint64_t, float* obs) const override {
    s.t = 0;
    std::fill(obs, obs + 10, 0.1f);
  }
  psd::env::StepOutcome step(psd::env::EnvState& s, const float* a, float* obs, double* f) const override {
    f[0] += a[0] * a[0];
    for (int k = 0; k < 10; ++k) obs[k] = 0.5f * obs[k] + 0.1f * a[k % 2];
    return {false, ++s.t >= 50};
  }
};

void BM_SacUpdate(benchmark::State& state) {
  const Sized env;
  psd::algo::SacOptions o;
  o.hidden = static_cast<int>(state.range(0));
  o.jobs = static_cast<int>(state.range(1));
  o.total_steps = 1500;
  o.start_steps = o.update_after = 500;
  o.eval_every = 0;
  for (auto _ : state) {
    auto r = psd::algo::train_sac(env, [](const float*, const float*, const double* f) { return -f[0]; }, o);
    benchmark::DoNotOptimize(r.alpha);
  }
  state.SetItemsProcessed(state.iterations() * 1000);  // updates
}
BENCHMARK(BM_SacUpdate)->ArgsProduct({{64, 256}, {1, 2}})->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
