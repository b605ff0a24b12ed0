// `psd reproduce pointbot`: BC, GAIL, RAIL, InfoGAIL*, PSD (eq. 10 signal),
// PSD-alpha* and subdominance minimisation on Point Bot.
#include "psd/experiments/pointbot.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>

#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/common/batched_rollout.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/core/error.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/dominance/stochastic.hpp"
#include "psd/experiments/pointbot_data.hpp"
#include "psd/io/csv.hpp"
#include "pointbot_figures.hpp"
#include "policy_baselines.hpp"
#include "policy_runs.hpp"
#include "policy_tables.hpp"

namespace psd::experiments {

void PointBotOptions::validate() const {
  if (iterations < 1 || alpha_iterations < 1 || gail_iterations < 1 || eval_rollouts < 1 || num_weights < 1 || jobs < 0)
    throw InvalidArgument("PointBotOptions: iterations, alpha_iterations, gail_iterations, eval_rollouts and num_weights must be >= 1");
  if (!(learning_rate > 0) || !(alpha_learning_rate > 0)) throw InvalidArgument("PointBotOptions: learning rates must be > 0");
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
constexpr const char* kExtraColumn = "obstacle_free_fraction";

// share of trajectories that never enter gray
double obstacle_free(const std::vector<algo::Trajectory>& trajectories) {
  double free = 0;
  for (const auto& t : trajectories) free += t.features[0] == 0 ? 1.0 : 0.0;
  return free / static_cast<double>(trajectories.size());
}

PolicyRow evaluate(const env::PointBot& bot, const std::string& method, const std::vector<algo::Trajectory>& trajectories,
                   const SampleSet& demos, const Matrix& thetas) {
  return evaluate_samples(method, algo::feature_set(bot, trajectories), demos, thetas, obstacle_free(trajectories), kPaper);
}

}  // namespace

PointBotReport run_pointbot(const PointBotOptions& in) {
  PointBotOptions o = in;
  o.validate();
  if (o.quick) {
    o.iterations = o.alpha_iterations = 20;
    o.gail_iterations = 5;
    o.eval_rollouts = 100;
    o.num_weights = 200;
  }
  const auto start = std::chrono::steady_clock::now();
  const env::PointBot bot;
  auto load = [&](const std::string& stem, bool noisy) {
    if (o.data_dir.empty()) return make_pointbot_demos(bot, 7, noisy);
    return read_pointbot_demos(bot, o.data_dir, stem);
  };
  const PointBotDemos demos = load("demos", false), noisy = load("demos_noisy", true);
  const SampleSet demo_set = algo::feature_set(bot, demos.trajectories, demos.labels);
  const SampleSet noisy_set = algo::feature_set(bot, noisy.trajectories, noisy.labels);
  Rng weight_rng(o.seed);
  const Matrix thetas = dominance::random_simplex_weights(o.num_weights, 3, weight_rng);

  algo::BehaviorCloningOptions bc_opt;
  bc_opt.seed = o.seed;
  if (o.quick) bc_opt.iterations = 200;
  const algo::BehaviorCloningResult bc = algo::behavior_cloning(demos.trajectories, 4, 2, bc_opt);
  const algo::BehaviorCloningResult bc_noisy = algo::behavior_cloning(noisy.trajectories, 4, 2, bc_opt);

  // the three PSD runs (PSD, PSD-alpha*, PSD on the noisy demonstrations), in parallel
  const std::vector<PsdRun> runs{{"PSD", "psd", &demo_set, &bc.policy, false, o.iterations},
                                 {"PSD-alpha*", "psd_alpha", &demo_set, &bc.policy, true, o.alpha_iterations},
                                 {"PSD (noisy demos)", "psd_noisy", &noisy_set, &bc_noisy.policy, false, o.iterations},
                                 {"Subdominance minimisation", "subdominance", &demo_set, &bc.policy, false, o.iterations}};
  PsdRunSettings settings;
  settings.trainer.learning_rate = o.learning_rate;
  settings.trainer.alpha_learning_rate = o.alpha_learning_rate;
  settings.trainer.signal = algo::PsdSignal::kDemoNormalization;  // Section 4.3 for Point Bot
  settings.trainer.checkpoint_every = 100;
  settings.seed = o.seed;
  settings.seed_stream = 10;
  settings.checkpoint_dir = o.out_dir + "/checkpoints";
  settings.resume = o.resume;
  settings.jobs = o.jobs;
  settings.on_progress = o.on_progress;
  std::vector<algo::PsdTrainResult> trained = train_psd_runs(bot, {runs.begin(), runs.begin() + 3}, settings);
  trained.push_back(train_subdominance_run(bot, runs[3], settings, 13));
  // GAIL, RAIL and InfoGAIL* (per-mode behaviour cloning, then GAIL per mode)
  const BaselineSettings base = baseline_settings(settings, bc_opt, o.gail_iterations, 30, 40);
  const BaselineResults baselines = train_baselines(bot, demos.trajectories, demos.labels, bc.policy, base);

  // evaluation with fresh rollouts (seeded apart from training)
  PointBotReport rep;
  auto write = [&](const std::string& name, const std::string& text) {
    io::write_file_atomic(o.out_dir + "/" + name, text);
    rep.files.push_back(o.out_dir + "/" + name);
  };
  auto eval_rollouts = [&](const algo::GaussianMlp& p, std::uint64_t stream) {
    return evaluation_rollouts(bot, p, o.eval_rollouts, Rng::child(o.seed, 1000 + stream).next_u64());
  };
  PointBotRollouts roll;
  roll.learners.bc = eval_rollouts(bc.policy, 1);
  roll.learners.psd = eval_rollouts(trained[0].best_policy, 2);
  roll.learners.psd_alpha = eval_rollouts(trained[1].best_policy, 3);
  roll.bc_noisy = eval_rollouts(bc_noisy.policy, 4);
  roll.psd_noisy = eval_rollouts(trained[2].best_policy, 5);
  roll.learners.subdominance = eval_rollouts(trained[3].best_policy, 6);
  roll.learners.gail = eval_rollouts(baselines.gail.policy, 7);
  roll.learners.rail = eval_rollouts(baselines.rail.policy, 8);
  roll.learners.infogail =
      mixture_evaluation_rollouts(bot, baselines.infogail.mixture, o.eval_rollouts, Rng::child(o.seed, 1009).next_u64());
  rep.table = table2_rows(bot, demos.trajectories, roll.learners, thetas, obstacle_free, kPaper);
  const PolicyRow bcn = evaluate(bot, "Behavior Cloning (noisy demos)", roll.bc_noisy, noisy_set, thetas);
  const PolicyRow psdn = evaluate(bot, "PSD (noisy demos)", roll.psd_noisy, noisy_set, thetas);

  write("table2_pointbot.csv", table_csv(rep.table, kExtraColumn));
  write("table2_pointbot.md", table_markdown(rep.table, "obstacle-free rollouts"));
  for (auto& f : write_learner_files(o.out_dir, bot, runs, trained, bc.policy, baselines)) rep.files.push_back(std::move(f));
  for (auto& f : write_pointbot_figures(o.out_dir, bot, demos, noisy, roll, learner_curves(runs, trained, baselines)))
    rep.files.push_back(std::move(f));

  // summary: what holds
  const PolicyRow &b = rep.table[1], &p = rep.table[5], &a = rep.table[6];
  auto holds = [](bool x) { return x ? "holds" : "does not hold"; };
  std::string s = "# Point Bot (Section 4.3): what holds here\n\n";
  s += fmt::format("Seed {}{}; {} evaluation rollouts per policy, {} random reward weights. PSD: {} iterations, PSD-alpha*: {}, "
                   "Adam learning rate {}; GAIL, RAIL and each InfoGAIL* mode: {} iterations.\n\n", o.seed,
                   o.quick ? " (--quick)" : "", o.eval_rollouts, o.num_weights, o.iterations, o.alpha_iterations, o.learning_rate,
                   o.gail_iterations);
  s += table_markdown(rep.table, "obstacle-free rollouts") + "\n";
  s += fmt::format("- PSD and PSD-alpha* keep both modes (share of obstacle-free rollouts {:.2f} and {:.2f}; the demonstrations: {:.2f}): {}.\n",
                   p.mode_share, a.mode_share, rep.table[0].mode_share,
                   holds(p.mode_share > 0.1 && p.mode_share < 0.9 && a.mode_share > 0.1 && a.mode_share < 0.9));
  s += fmt::format("- Their minimum Pareto dominance is above zero and above BC's ({:.3f}, {:.3f} vs {:.3f}): {}.\n", p.pareto_min,
                   a.pareto_min, b.pareto_min, holds(p.pareto_min > 0 && a.pareto_min > 0 && p.pareto_min > b.pareto_min && a.pareto_min > b.pareto_min));
  s += fmt::format("- Their (strict) stochastic-dominance rate is far above BC's ({:.3f}, {:.3f} vs {:.3f}): {}.\n", p.strict_rate,
                   a.strict_rate, b.strict_rate, holds(p.strict_rate > b.strict_rate + 0.1 && a.strict_rate > b.strict_rate + 0.1));
  s += baseline_claims(rep.table, "obstacle-free share");
  s += fmt::format("- Figure 12 (noisy demonstrations): BC min/avg Pareto {:.3f}/{:.3f}, PSD {:.3f}/{:.3f}; stochastic {:.3f} vs {:.3f}.\n",
                   bcn.pareto_min, bcn.pareto_avg, psdn.pareto_min, psdn.pareto_avg, bcn.dominance_rate, psdn.dominance_rate);
  s += "\nOur demonstrations are scripted (docs/pointbot.md), not the paper's human ones, so the numbers differ; the paper's "
       "values are typed in from its Table 2 for comparison.\n";
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s += fmt::format("\nRun time: {:.1f} s.\n", rep.seconds);
  rep.summary = s;
  write("summary.md", s);
  return rep;
}

}  // namespace psd::experiments
