// Benchmarks of the core library (docs/performance.md lists the targets):
// exact OT on a K = 3 subdominance cost with uniform weights, the stochastic
// dominance rate, and the PSS bracket. Fixed seeds; inputs built outside the
// timed loop.
#include <benchmark/benchmark.h>

#include <cmath>

#include "psd/core/rng.hpp"
#include "psd/dominance/match.hpp"
#include "psd/dominance/pss.hpp"
#include "psd/dominance/stochastic.hpp"
#include "psd/dominance/subdominance.hpp"
#include "psd/ot/exact.hpp"
#include "psd/ot/sinkhorn.hpp"

namespace {

psd::SampleSet uniform_features(psd::Rng& rng, int n, int k) {
  psd::Matrix f(n, k);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < k; ++c) f(i, c) = rng.uniform();
  return psd::SampleSet(f);
}

// Algorithm 1's matching: psd.match(..., solver="quadratic", reg=0.001) on
// N rollouts x M demonstrations, uniform K = 3 features, beta = 0.001
void BM_QuadraticMatch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  psd::Rng rng(2);
  const auto imit = uniform_features(rng, n, 3), demos = uniform_features(rng, m, 3);
  psd::dominance::MatchOptions o;
  o.solver = psd::dominance::MatchSolver::kQuadratic;
  o.reg = 1e-3;
  o.margin = 1e-3;
  double error = 0;
  long iterations = 0;
  for (auto _ : state) {
    const auto r = psd::dominance::match(imit, demos, o);
    error = r.marginal_error;
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["marginal_error"] = error;
  state.counters["iterations"] = static_cast<double>(iterations);
}
BENCHMARK(BM_QuadraticMatch)->Args({30, 10})->Args({240, 30})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QuadraticMatch)->Args({1000, 100})->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_ExactOT(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), m = static_cast<int>(state.range(1));
  psd::Rng rng(1);
  const auto imit = uniform_features(rng, n, 3), demos = uniform_features(rng, m, 3);
  const psd::Matrix cost = psd::dominance::subdominance_matrix(imit, demos, psd::Vector::Ones(3), 0.0, psd::Sense::kCost);
  long pivots = 0;
  for (auto _ : state) {
    const auto r = psd::ot::solve_exact(imit.weights(), demos.weights(), cost);
    pivots = r.iterations;
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["pivots"] = static_cast<double>(pivots);
}
BENCHMARK(BM_ExactOT)->Args({30, 10})->Args({100, 100})->Args({1000, 1000})->Args({3000, 3000})->Unit(benchmark::kMillisecond);

// dominance::match's exact solver on N x N, uniform K = 3 features, beta = 0:
// range(1) 1 prices from a dense copy of the cost (the default below 64 MiB),
// 0 from the features (dense_cost_bytes = 0); the same pivots either way
void BM_ExactMatch(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  psd::Rng rng(1);
  const auto imit = uniform_features(rng, n, 3), demos = uniform_features(rng, n, 3);
  psd::dominance::MatchOptions o;
  if (state.range(1) == 0) o.dense_cost_bytes = 0;
  long pivots = 0;
  for (auto _ : state) {
    const auto r = psd::dominance::match(imit, demos, o);
    pivots = r.iterations;
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["pivots"] = static_cast<double>(pivots);
  state.SetLabel(state.range(1) ? "dense copy" : "from the features");
}
BENCHMARK(BM_ExactMatch)->ArgsProduct({{1000}, {0, 1}})->Unit(benchmark::kMillisecond);

// Many small exact problems at once (ot::solve_exact_batch on psd's work
// queue): range(0) problems of range(1) x range(2), uniform weights;
// range(3) 0: uniform random costs, 1: subdominance costs of uniform K = 3
// features with beta = 0.001 (Algorithm 1's matchings). range(4): workers.
void BM_ExactOTBatch(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1)), m = static_cast<int>(state.range(2));
  psd::Rng rng(3);
  psd::Matrix costs(static_cast<Eigen::Index>(count) * n, m);
  for (int p = 0; p < count; ++p) {
    if (state.range(3) == 0) {
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) costs(p * n + i, j) = rng.uniform();
    } else {
      const auto imit = uniform_features(rng, n, 3), demos = uniform_features(rng, m, 3);
      costs.middleRows(p * n, n) = psd::dominance::subdominance_matrix(imit, demos, psd::Vector::Ones(3), 1e-3, psd::Sense::kCost);
    }
  }
  const psd::Matrix a = psd::Matrix::Constant(count, n, 1.0 / n), b = psd::Matrix::Constant(count, m, 1.0 / m);
  double pivots = 0;
  for (auto _ : state) {
    const auto results = psd::ot::solve_exact_batch(a, b, costs, {}, static_cast<int>(state.range(4)));
    pivots = 0;
    for (const auto& r : results) pivots += static_cast<double>(r.iterations);
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["pivots/problem"] = pivots / count;
  state.SetLabel(state.range(3) == 0 ? "uniform random costs" : "subdominance costs");
}
BENCHMARK(BM_ExactOTBatch)
    ->ArgsProduct({{1000}, {30}, {10}, {0, 1}, {1, 2}})
    ->ArgsProduct({{100}, {240}, {30}, {0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// the Sinkhorn instance of docs/performance.md: 1000 x 1000, K = 3 subdominance cost,
// uniform marginals, marginals to 1e-9; reg = 10^-range(1)
void BM_Sinkhorn(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  psd::Rng rng(1);
  const auto imit = uniform_features(rng, n, 3), demos = uniform_features(rng, n, 3);
  const psd::Matrix cost = psd::dominance::subdominance_matrix(imit, demos, psd::Vector::Ones(3), 0.0, psd::Sense::kCost);
  psd::ot::SinkhornOptions options;
  options.epsilon = std::pow(10.0, -static_cast<double>(state.range(1)));
  options.tolerance = 1e-9;
  psd::ot::TransportResult r;
  for (auto _ : state) {
    r = psd::ot::solve_sinkhorn(imit.weights(), demos.weights(), cost, options);
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["iterations"] = static_cast<double>(r.iterations);
  state.counters["marginal_error"] = r.marginal_error;
  state.counters["optimal"] = r.status == psd::ot::Status::kOptimal;
}
BENCHMARK(BM_Sinkhorn)->Args({1000, 2})->Args({1000, 3})->Unit(benchmark::kMillisecond);

void BM_DominanceRate(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  psd::Rng rng(2);
  const auto imit = uniform_features(rng, n, 3), demos = uniform_features(rng, n, 3);
  psd::Rng wr(0);
  const psd::Matrix thetas = psd::dominance::random_simplex_weights(1000, 3, wr);
  for (auto _ : state) {
    const auto r = psd::dominance::dominance_rate(imit, demos, thetas, psd::Sense::kCost, threads);
    benchmark::DoNotOptimize(r.rate);
  }
}
BENCHMARK(BM_DominanceRate)->Args({1000, 1})->Args({1000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

// the PSS targets of docs/performance.md: K = 3 at 200 x 200 and K = 4 at 100 x 100 exact; K = 3
// at 1000 x 1000 and K = 5 at 100 x 100 as measured (budget: 5 million regions)
void BM_PssBracket(benchmark::State& state) {
  const int k = static_cast<int>(state.range(0)), n = static_cast<int>(state.range(1));
  psd::Rng rng(3);
  const auto imit = uniform_features(rng, n, k), demos = uniform_features(rng, n, k);
  psd::dominance::PssOptions options;
  options.max_nodes = 5'000'000;
  psd::dominance::PssResult r;
  for (auto _ : state) {
    r = psd::dominance::pluralistic_subdominance(imit, demos, psd::Sense::kCost, options);
    benchmark::ClobberMemory();
  }
  state.counters["lower"] = r.lower;
  state.counters["gap"] = r.upper - r.lower;
  state.counters["exact"] = r.exact;
  state.counters["nodes"] = static_cast<double>(r.nodes);
}
BENCHMARK(BM_PssBracket)
    ->Args({2, 200})
    ->Args({3, 200})
    ->Args({4, 100})
    ->Args({3, 1000})
    ->Args({5, 100})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
