#pragma once
// One row of Table 2: an imitator's Pareto and stochastic dominance of the
// demonstrations, with the paper's values beside ours.
#include <string>

namespace psd::experiments {

struct PolicyRow {
  std::string method;
  double pareto_min = 0, pareto_avg = 0, pareto_max = 0, dominance_rate = 0, strict_rate = 0;
  double mode_share = 0;  // environment-specific share (Point Bot: obstacle-free rollouts; Reacher: red-target rollouts)
  double paper_min = 0, paper_avg = 0, paper_max = 0, paper_stochastic = 0;
};

}  // namespace psd::experiments
