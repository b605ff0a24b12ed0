// Reading and writing the files users give psd and get from it: a 10^6-row
// feature CSV (what psd match and psd evaluate read) and a regularised plan
// of 10^6 entries (what psd match --out writes), in MB/s.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "psd/core/file.hpp"
#include "psd/core/rng.hpp"
#include "psd/io/csv.hpp"
#include "psd/io/plan.hpp"

namespace {

// rows x 3 uniform features with 17 significant digits, as numpy or repr() write them
std::string feature_csv(int rows) {
  psd::Rng rng(4);
  std::string text = "f0,f1,f2\n";
  char buf[32];
  for (int i = 0; i < rows; ++i)
    for (int k = 0; k < 3; ++k) {
      std::snprintf(buf, sizeof buf, "%.17g%c", rng.uniform(), k == 2 ? '\n' : ',');
      text += buf;
    }
  return text;
}

void BM_ReadFeatureCsv(benchmark::State& state) {
  const auto rows = static_cast<int>(state.range(0));
  const std::string path = (std::filesystem::temp_directory_path() / "psd_bench_features.csv").string();
  const std::string text = feature_csv(rows);
  psd::write_file_atomic(path, text);
  for (auto _ : state) benchmark::DoNotOptimize(psd::io::read_sample_set_csv(path));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(text.size()));
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
  std::filesystem::remove(path);
}
BENCHMARK(BM_ReadFeatureCsv)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WritePlan(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  const bool npy = state.range(1) == 1;
  psd::dominance::MatchResult r;
  r.solver = psd::dominance::MatchSolver::kSinkhorn;
  psd::Rng rng(5);
  psd::Matrix plan(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) plan(i, j) = rng.uniform() / (double(n) * n);
  r.plan = psd::dominance::Plan(std::move(plan));
  r.row_dual = psd::Vector::Zero(n);
  r.col_dual = psd::Vector::Zero(n);
  const std::string path = (std::filesystem::temp_directory_path() / (npy ? "psd_bench_plan.npy" : "psd_bench_plan.csv")).string();
  psd::io::PlanFileOptions o;
  o.threshold = 0.0;  // every entry: the worst case
  for (auto _ : state) benchmark::DoNotOptimize(psd::io::write_plan(path, r, o));
  const auto bytes = static_cast<std::int64_t>(std::filesystem::file_size(path));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * bytes);
  state.SetLabel(npy ? "npy triplets" : "csv");
  std::filesystem::remove(path);
}
BENCHMARK(BM_WritePlan)->Args({1000, 0})->Args({1000, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
