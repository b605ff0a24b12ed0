// `psd reproduce pointbot`: Point Bot described for the policy-experiment runner.
#include "psd/experiments/pointbot.hpp"

#include <fmt/format.h>

#include "pointbot_figures.hpp"
#include "psd/experiments/pointbot_data.hpp"

namespace psd::experiments {

PolicyExperimentOptions pointbot_options() {
  PolicyExperimentOptions o;
  o.out_dir = "results/pointbot";
  o.iterations = 2000;          // C.2: 2000
  o.alpha_iterations = 4000;    // C.2: 4000
  o.gail_iterations = 1000;     // docs/baselines.md
  o.learning_rate = 3e-5;       // C.2: 3e-5
  o.alpha_learning_rate = 5e-4;  // C.2: 5e-4
  o.lambda = 1e-3;              // C.2: 0.001
  o.rollouts = 30;              // C.2: 30
  return o;
}

namespace {

// Table 2, Point Bot columns of the paper (Pareto min, avg, max; stochastic), typed in for comparison
const std::vector<PaperRow> kPaper{{"Demonstrations", 0.000, 0.222, 0.444, 0.000},
                                   {"Behavior Cloning", 0.001, 0.180, 0.353, 0.000},
                                   {"GAIL", 0.000, 0.015, 0.031, 0.002},
                                   {"RAIL", 0.000, 0.004, 0.031, 0.000},
                                   {"InfoGAIL*", 0.000, 0.227, 0.496, 0.000},
                                   {"PSD", 0.070, 0.326, 0.493, 0.420},
                                   {"PSD-alpha*", 0.080, 0.387, 0.642, 0.657}};

// share of trajectories that never enter gray
double obstacle_free(const std::vector<env::Trajectory>& trajectories) {
  double free = 0;
  for (const auto& t : trajectories) free += t.features[0] == 0 ? 1.0 : 0.0;
  return free / static_cast<double>(trajectories.size());
}

std::vector<Claim> pointbot_claims(const std::vector<PolicyRow>& table) {
  const PolicyRow &d = table[0], &b = table[1], &p = table[5], &a = table[6], &sub = table[7];
  std::vector<Claim> c;
  c.push_back({fmt::format("PSD and PSD-alpha* keep both modes (share of obstacle-free rollouts {:.2f} and {:.2f}; the "
                           "demonstrations: {:.2f})", p.mode_share, a.mode_share, d.mode_share),
               p.mode_share > 0.1 && p.mode_share < 0.9 && a.mode_share > 0.1 && a.mode_share < 0.9});
  c.push_back({fmt::format("Their minimum Pareto dominance is above zero and above BC's ({:.3f}, {:.3f} vs {:.3f})", p.pareto_min,
                           a.pareto_min, b.pareto_min),
               p.pareto_min > 0 && a.pareto_min > 0 && p.pareto_min > b.pareto_min && a.pareto_min > b.pareto_min});
  c.push_back({fmt::format("Their strict stochastic-dominance rate is far above BC's ({:.3f}, {:.3f} vs {:.3f})", p.strict_rate,
                           a.strict_rate, b.strict_rate),
               p.strict_rate > b.strict_rate + 0.1 && a.strict_rate > b.strict_rate + 0.1});
  c.push_back({fmt::format("PSD-alpha* is ahead of PSD on average Pareto dominance and the strict rate ({:.3f} vs {:.3f}, {:.3f} "
                           "vs {:.3f}; the paper: .387 vs .326, .657 vs .420)", a.pareto_avg, p.pareto_avg, a.strict_rate, p.strict_rate),
               a.pareto_avg >= p.pareto_avg && a.strict_rate >= p.strict_rate});
  c.push_back({fmt::format("Subdominance minimisation keeps one mode (Figure 11; obstacle-free share {:.2f})", sub.mode_share),
               sub.mode_share < 0.1 || sub.mode_share > 0.9});
  return c;
}

}  // namespace

PolicyExperimentReport run_pointbot(const PolicyExperimentOptions& options) {
  static const env::PointBot bot;
  const auto load = [&](const std::string& stem, bool noisy, std::uint64_t seed) {
    return options.data_dir.empty() ? make_pointbot_demos(bot, seed, noisy) : read_demonstrations(bot, options.data_dir, stem);
  };
  PolicyExperiment x;
  x.title = "Point Bot";
  x.env = &bot;
  x.demos = load("demos", false, kPointBotTrainingSeed);
  x.withheld = load("demos_withheld", false, kPointBotWithheldSeed);
  x.noisy = load("demos_noisy", true, kPointBotTrainingSeed);
  x.signal = algo::PsdSignal::kDemoNormalization;  // Section 4.3 for Point Bot
  x.checkpoint_every = 100;
  x.baseline_rollouts = 30;
  x.quick = QuickBudget{20, 5, 200, 100, 200};
  x.paper = kPaper;
  x.table_stem = "pointbot";
  x.share_column = "obstacle_free_fraction";
  x.share_label = "obstacle-free rollouts";
  x.share_name = "obstacle-free share";
  x.share = obstacle_free;
  x.figures = [&x](const std::string& dir, const PolicyExperimentRollouts& r) {
    return write_pointbot_figures(dir, bot, x.demos, *x.noisy, r);
  };
  x.claims = pointbot_claims;
  x.closing_note = "Our demonstrations are scripted (docs/pointbot.md), not the paper's human ones, so the numbers differ; the "
                   "paper's values are typed in from its Table 2 for comparison.";
  return run_policy_experiment(x, options);
}

}  // namespace psd::experiments
