// psd aggregate: per-seed tables to means, medians and IQMs with intervals (docs/statistics.md).
#include <iostream>

#include "commands.hpp"
#include "psd/experiments/aggregate.hpp"

namespace psd::cli {

Runner add_aggregate(CLI::App& app) {
  auto o = std::make_shared<experiments::AggregateOptions>();
  app.add_option("tables", o->inputs,
                 "Per-seed tables: table2_<env>_seed_<S>.csv (psd reproduce, psd study), or CSVs with a seed column, a method "
                 "column and metric columns")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--metrics", o->metrics, "Metric columns, comma-separated (default: every measured column)")->delimiter(',');
  app.add_option("--reference", o->reference,
                 "Learner the paired differences are against (auto: PSD when the tables have it; empty: none)")
      ->capture_default_str();
  app.add_option("--confidence", o->confidence, "Two-sided level of the intervals")
      ->check(in_range(0.0, 1.0, true))
      ->capture_default_str();
  app.add_option("--resamples", o->n_resamples, "Bootstrap resamples (>= 100)")->check(CLI::Range(100, 100000000))->capture_default_str();
  app.add_option("--seed", o->seed, "Seed of the bootstrap")->capture_default_str();
  app.add_option("--out", o->out_dir, "Folder for aggregate.csv, aggregate.md and aggregate.png/.svg (default: print only)");
  return [o]() {
    const experiments::AggregateReport r = experiments::aggregate(*o);
    std::cout << r.markdown;
    if (!r.files.empty()) {
      std::cout << "\nwrote:";
      for (const auto& f : r.files) std::cout << " " << f;
      std::cout << "\n";
    }
    return 0;
  };
}

}  // namespace psd::cli
