#pragma once
// One row of Table 2: an imitator's Pareto and stochastic dominance of the
// demonstrations, with the paper's values beside ours.
#include <limits>
#include <string>

namespace psd::experiments {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// One paper row of Table 2 (Pareto min, avg, max; stochastic), typed in for comparison.
struct PaperRow {
  const char* method;
  double min, avg, max, stochastic;
};

struct PolicyRow {
  std::string method;
  double pareto_min = 0, pareto_avg = 0, pareto_max = 0, dominance_rate = 0, strict_rate = 0;
  double mode_share = 0;  // environment-specific share (Point Bot: obstacle-free rollouts; Reacher: red-target rollouts)
  // the paper's values; NaN where the paper has no such row
  double paper_min = kNoValue, paper_avg = kNoValue, paper_max = kNoValue, paper_stochastic = kNoValue;
};

}  // namespace psd::experiments
