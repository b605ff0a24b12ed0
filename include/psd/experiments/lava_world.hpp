#pragma once
// `psd reproduce lava-world`: Table 1 and Figures 4, 5 and 6 of Section 4.2.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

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

struct LavaWorldReport {
  std::vector<MethodRow> table;  // Demonstrations, MaxEnt IRL, LPAL, BROIL, PSD
  std::vector<int> train_sizes;  // 2..12
  std::vector<std::vector<double>> rate_mean, rate_stderr;  // [method][size], Figure 6
  std::vector<std::string> files;  // written outputs
  std::string summary;             // summary.md text
  double seconds = 0;
};

LavaWorldReport run_lava_world(const LavaWorldOptions& options);

}  // namespace psd::experiments
