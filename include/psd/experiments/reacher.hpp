#pragma once
// `psd reproduce reacher`: BC, GAIL, RAIL, InfoGAIL*, PSD (eq. 11 signal),
// PSD-alpha* and subdominance minimisation on the two-target MuJoCo Reacher
// (Section 4.3): Table 2's Reacher rows and the Reacher panels of Figure 8.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "psd/experiments/policy_row.hpp"

namespace psd::experiments {

struct ReacherOptions {
  std::string out_dir = "results/reacher";
  std::string data_dir;          // folder with demos.csv and demos_steps.csv (required: experts take minutes to train)
  std::uint64_t seed = 0;
  bool quick = false;            // 10 PSD and 5 GAIL iterations, 200 BC steps, 100 evaluation rollouts
  int jobs = 0;
  int iterations = 400;          // PSD (C.2: 400)
  int alpha_iterations = 1000;   // PSD-alpha* (C.2: 1000)
  int gail_iterations = 300;     // GAIL, RAIL and each InfoGAIL* mode (docs/baselines.md)
  double learning_rate = 3e-3;   // C.2: 3e-3
  double alpha_learning_rate = 1e-2;  // C.2: 1e-2
  double lambda = 0.01;          // quadratic regularisation of the matching (C.2: 1000; docs/reacher.md explains ours)
  int rollouts = 60;             // per iteration (C.2: 60)
  int eval_rollouts = 1000;
  int num_weights = 1000;
  bool resume = false;
  std::function<void(const std::string& learner, int done, int total, const std::string& detail)> on_progress;
  void validate() const;
};

struct ReacherReport {
  std::vector<PolicyRow> table;  // mode_share = share of rollouts ending nearer the red target
  std::vector<std::string> files;
  std::string summary;
  double seconds = 0;
};

ReacherReport run_reacher(const ReacherOptions& options);

}  // namespace psd::experiments
