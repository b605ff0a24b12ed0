#pragma once
// `psd reproduce lava-world`: Table 1 and Figures 4, 5 and 6 of Section 4.2.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "psd/algo/fully_realizable_psd.hpp"
#include "psd/env/grid_world.hpp"

namespace psd::experiments {

struct LavaWorldOptions {
  std::string out_dir = "results/lava_world";  // created if missing
  std::string data_dir;       // folder with candidates.csv and demos.csv; empty: generate them
  int splits = 100;           // random 12 + 12 train/test splits of the 24 demonstrations
  int num_weights = 1000;     // random simplex reward weights for the dominance rate
  std::uint64_t seed = 0;     // seeds the splits, the weights and the MCMC chains
  bool quick = false;         // 3 splits, 200 weights, short MCMC: seconds, for tests
  int jobs = 0;               // worker threads over splits (0: this process's share of the cores, resolve_jobs)
  double broil_lambda = 0.5;  // BROIL's weight on expected return
  double broil_alpha = 0.95;  // BROIL's CVaR level
  std::function<void(int done, int total)> on_progress;  // called after each split
  void validate() const;
};

struct MethodRow {
  std::string method;
  double pareto_min = 0, pareto_avg = 0, pareto_max = 0;  // means over splits (12 training demos)
  double strict_rate = 0;           // strict stochastic-dominance rate, mean over splits (Table 1's and Figure 6's rate)
  double weak_rate = 0;             // weak, mean over splits
  double matched_subdominance = 0;  // mean eq. (8) value against the withheld half
  double certified_fraction = 0;    // splits whose eq. (8) value is zero (PSD certified)
  double paper_min = 0, paper_avg = 0, paper_max = 0;  // Table 1 of the paper
};

// One split's scores of one method against its withheld half, the method
// fitted on the full training half (splits.csv).
struct SplitRow {
  int split = 0;
  std::string method;
  double pareto_min = 0, pareto_avg = 0, pareto_max = 0;
  double strict_rate = 0, weak_rate = 0;
  double matched_subdominance = 0;  // eq. (8) value
};

// What Figures 4 and 5 draw: split 0, its learners fitted on the full
// training half.
struct LavaWorldFigureData {
  env::GridWorld world;
  SampleSet train, test;
  algo::FullyRealizableResult psd;  // eq. (9) on train
  Matrix test_plan;                 // eq. (8)'s plan of PSD's imitator against test
  std::vector<SampleSet> curves;    // Figure 5's cost distributions: test, PSD, MaxEnt IRL, BROIL
  std::vector<std::string> curve_names;
};

struct LavaWorldReport {
  std::vector<MethodRow> table;  // Demonstrations, MaxEnt IRL, LPAL, BROIL, PSD
  std::vector<SplitRow> splits;  // per split, in split then method order
  std::vector<int> train_sizes;  // 2..12
  std::vector<std::vector<double>> rate_mean, rate_stderr;  // [method][size], Figure 6
  std::optional<LavaWorldFigureData> figure_data;
  std::vector<std::string> files;  // written outputs (write_lava_world's)
  std::string summary;             // summary.md text
  double seconds = 0;              // compute_lava_world's wall clock
};

// The experiment's numbers; writes nothing. Under MPI every rank computes its
// share of the splits and only the root's report is filled (the others' are
// empty).
LavaWorldReport compute_lava_world(const LavaWorldOptions& options);

// Writes table1.csv/.md, figure6.csv, splits.csv, Figures 4-6 (PNG and SVG)
// and summary.md into out_dir (created if missing); returns the paths
// written. An empty report (another rank's) writes nothing.
std::vector<std::string> write_lava_world(const LavaWorldReport& report, const std::string& out_dir);

// compute_lava_world, then write_lava_world into options.out_dir.
LavaWorldReport run_lava_world(const LavaWorldOptions& options);

}  // namespace psd::experiments
