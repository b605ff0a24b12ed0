#pragma once
// One row of Table 2: an imitator's Pareto and stochastic dominance of the
// withheld demonstrations, with the paper's values beside ours; and the
// claims a summary checks on a table.
#include <limits>
#include <string>
#include <vector>

namespace psd::experiments {

inline constexpr double kNoValue = std::numeric_limits<double>::quiet_NaN();

// The learners of the policy experiments (and the Demonstrations row), by
// the names Table 2's rows give them.
enum class Learner {
  kDemonstrations,
  kBehaviorCloning,
  kGail,
  kRail,
  kInfoGail,
  kPsd,
  kPsdAlpha,
  kSubdominance,
  kPsdAlphaDescent,  // the ablation row (extras)
  kPsdNoisy,         // PSD on the noisy demonstrations (Point Bot's Figure 12)
  kBehaviorCloningNoisy,  // BC on the noisy demonstrations (the same figure)
};
// The row's method name: "Demonstrations", "Behavior Cloning", "GAIL", "RAIL",
// "InfoGAIL*", "PSD", "PSD-alpha*", "Subdominance minimisation",
// "PSD-alpha* (ablation: alpha descent)", "PSD (noisy demos)",
// "Behavior Cloning (noisy demos)".
const char* to_string(Learner learner);

// One paper row of Table 2 (Pareto min, avg, max; stochastic), typed in for comparison.
struct PaperRow {
  Learner method;
  double min, avg, max, stochastic;
};

// The measured columns of a row: one seed's values, or their mean or
// standard deviation over seeds.
struct PolicyStats {
  double pareto_min = 0, pareto_avg = 0, pareto_max = 0;  // Pareto dominance of each withheld demonstration
  double weak_rate = 0;       // weak stochastic dominance, fraction of the random reward weights (raw features)
  double strict_rate = 0;     // strict: the headline, as the paper's "strictly better"
  double strict_rate_standardized = 0;  // strict, the weights applied to f_k / sigma_k (sigma: the withheld demonstrations')
  std::vector<double> first_order;      // per feature: 1 if f_k alone strictly first-order dominates, else 0
  double mode_share = 0;  // environment-specific share (Point Bot: obstacle-free rollouts; Reacher: red-target rollouts)
};

struct PolicyRow : PolicyStats {
  std::string method;
  PolicyStats sd;  // standard deviation over seeds (population, /N); zeros for one seed
  // over the seeds as well: median, interquartile mean (psd::stats::iqm) and
  // the extremes; for one seed, each is the value itself
  PolicyStats median, iqm, low, high;
  int seeds = 1;
  // the paper's values; NaN where the paper has no such row
  double paper_min = kNoValue, paper_avg = kNoValue, paper_max = kNoValue, paper_stochastic = kNoValue;
};

// A statement of the paper checked on a table.
struct Claim {
  std::string text;  // with the numbers it compares
  bool holds = false;
  std::string name;  // a short stable name ("psd-min-above-baselines"); empty for the summaries' extra lines
};


// The row of `method`; InvalidArgument when the table has none.
const PolicyRow& find_row(const std::vector<PolicyRow>& table, const std::string& method);
inline const PolicyRow& find_row(const std::vector<PolicyRow>& table, Learner learner) { return find_row(table, to_string(learner)); }

}  // namespace psd::experiments
