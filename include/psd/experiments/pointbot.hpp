#pragma once
// `psd reproduce pointbot`: behaviour cloning, GAIL, RAIL, InfoGAIL*, PSD,
// PSD-alpha* and subdominance minimisation on Point Bot (Section 4.3):
// Table 2's Point Bot rows and Figures 8, 11 and 12.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "psd/experiments/policy_row.hpp"

namespace psd::experiments {

struct PointBotOptions {
  std::string out_dir = "results/pointbot";
  std::string data_dir;          // folder with demos.csv / demos_steps.csv (+ noisy); empty: generate
  std::uint64_t seed = 0;
  bool quick = false;            // 20 PSD and 5 GAIL iterations, 200 BC steps, 100 evaluation rollouts: seconds
  int jobs = 0;                  // learners trained in parallel (0: hardware concurrency)
  int iterations = 2000;         // PSD (C.2: 2000)
  int alpha_iterations = 4000;   // PSD-alpha* (C.2: 4000)
  int gail_iterations = 1000;    // GAIL, RAIL and each InfoGAIL* mode (docs/baselines.md)
  double learning_rate = 3e-4;   // Adam on the policy (C.2: 3e-5; docs/pointbot.md explains ours)
  double alpha_learning_rate = 5e-4;
  int eval_rollouts = 1000;
  int num_weights = 1000;
  bool resume = false;           // continue from the checkpoints in out_dir/checkpoints
  // after each iteration of each PSD run: learner name, iterations done, total, and its log entry
  std::function<void(const std::string& learner, int done, int total, const std::string& detail)> on_progress;
  void validate() const;
};

struct PointBotReport {
  std::vector<PolicyRow> table;
  std::vector<std::string> files;
  std::string summary;
  double seconds = 0;
};

PointBotReport run_pointbot(const PointBotOptions& options);

}  // namespace psd::experiments
