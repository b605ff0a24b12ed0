// `psd reproduce reacher`: BC, GAIL, RAIL, InfoGAIL*, PSD, PSD-alpha* and
// subdominance minimisation on the two-target Reacher.
#include "psd/experiments/reacher.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "policy_baselines.hpp"
#include "policy_runs.hpp"
#include "policy_tables.hpp"
#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/common/batched_rollout.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/core/error.hpp"
#include "psd/dominance/stochastic.hpp"
#include "psd/experiments/reacher_data.hpp"
#include "psd/io/csv.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

void ReacherOptions::validate() const {
  if (data_dir.empty()) throw InvalidArgument("ReacherOptions.data_dir: the demonstrations folder is required (psd generate reacher)");
  if (iterations < 1 || alpha_iterations < 1 || gail_iterations < 1 || eval_rollouts < 1 || num_weights < 1 || rollouts < 1 || jobs < 0)
    throw InvalidArgument("ReacherOptions: iterations, alpha_iterations, gail_iterations, rollouts and evaluation sizes must be >= 1");
  if (!(learning_rate > 0) || !(alpha_learning_rate > 0) || !(lambda > 0))
    throw InvalidArgument("ReacherOptions: learning rates and lambda must be > 0");
}

namespace {

// Table 2, Reacher columns of the paper, typed in for comparison
const std::vector<PaperRow> kPaper{{"Demonstrations", 0.000, 0.144, 0.333, 0.000},
                                   {"Behavior Cloning", 0.001, 0.154, 0.290, 0.000},
                                   {"GAIL", 0.000, 0.005, 0.023, 0.425},
                                   {"RAIL", 0.000, 0.000, 0.000, 0.000},
                                   {"InfoGAIL*", 0.409, 0.474, 0.500, 0.071},
                                   {"PSD", 0.452, 0.498, 0.547, 0.561},
                                   {"PSD-alpha*", 0.466, 0.500, 0.534, 0.662}};

// share of trajectories whose last fingertip position is nearer the red target
double red_share(const env::Reacher& env, const std::vector<algo::Trajectory>& trs) {
  double red = 0;
  for (const auto& t : trs) {
    const double x = t.positions[t.positions.size() - 2], y = t.positions.back();
    const double dr = std::hypot(x - env.spec().red[0], y - env.spec().red[1]);
    const double dy = std::hypot(x - env.spec().yellow[0], y - env.spec().yellow[1]);
    red += dr < dy ? 1.0 : 0.0;
  }
  return red / static_cast<double>(trs.size());
}

plot::Panel path_panel(const env::Reacher& env, const std::string& title, const std::vector<algo::Trajectory>& trs) {
  plot::Panel p;
  p.title = title;
  p.x_min = p.y_min = -0.23;
  p.x_max = p.y_max = 0.23;
  p.x_label = "x";
  p.y_label = "y";
  p.legend = false;
  plot::Series reach{{}, {}, {}, "", plot::Color{180, 180, 180}, plot::Style::kLine, 1.0};
  for (int k = 0; k <= 100; ++k) {
    reach.x.push_back(0.21 * std::cos(2 * M_PI * k / 100));
    reach.y.push_back(0.21 * std::sin(2 * M_PI * k / 100));
  }
  p.series.push_back(reach);
  const int shown = std::min<int>(30, static_cast<int>(trs.size()));
  for (int i = 0; i < shown; ++i) {
    // spread the shown samples over the whole set (demonstrations are ordered by target)
    const auto& t = trs[static_cast<std::size_t>(i) * trs.size() / static_cast<std::size_t>(shown)];
    const double x = t.positions[t.positions.size() - 2], y = t.positions.back();
    const bool red = std::hypot(x - env.spec().red[0], y - env.spec().red[1]) < std::hypot(x - env.spec().yellow[0], y - env.spec().yellow[1]);
    plot::Series s{{}, {}, {}, "", red ? plot::Color{214, 39, 40, 0.6} : plot::Color{200, 160, 0, 0.7}, plot::Style::kLine, 1.2};
    for (std::size_t k = 0; k + 1 < t.positions.size(); k += 2) {
      s.x.push_back(t.positions[k]);
      s.y.push_back(t.positions[k + 1]);
    }
    p.series.push_back(std::move(s));
  }
  p.series.push_back({{env.spec().red[0]}, {env.spec().red[1]}, {}, "", plot::kRed, plot::Style::kPoints, 2.0, 2.2});
  p.series.push_back({{env.spec().yellow[0]}, {env.spec().yellow[1]}, {}, "", plot::Color{230, 190, 0}, plot::Style::kPoints, 2.0, 2.2});
  return p;
}

}  // namespace

ReacherReport run_reacher(const ReacherOptions& in) {
  ReacherOptions o = in;
  o.validate();
  if (o.quick) {
    o.iterations = o.alpha_iterations = 10;
    o.gail_iterations = 5;
    o.eval_rollouts = 100;
    o.num_weights = 200;
  }
  const auto start = std::chrono::steady_clock::now();
  const env::Reacher env;
  const ReacherDemos demos = read_reacher_demos(env, o.data_dir);
  const SampleSet demo_set = algo::feature_set(env, demos.trajectories, demos.labels);
  Rng weight_rng(o.seed);
  const Matrix thetas = dominance::random_simplex_weights(o.num_weights, 2, weight_rng);

  algo::BehaviorCloningOptions bc_opt;
  bc_opt.seed = o.seed;
  if (o.quick) bc_opt.iterations = 200;
  const auto bc = algo::behavior_cloning(demos.trajectories, env.observation_size(), env.action_size(), bc_opt);

  const std::vector<PsdRun> runs{{"PSD", "psd", &demo_set, &bc.policy, false, o.iterations},
                                 {"PSD-alpha*", "psd_alpha", &demo_set, &bc.policy, true, o.alpha_iterations},
                                 {"Subdominance minimisation", "subdominance", &demo_set, &bc.policy, false, o.iterations}};
  PsdRunSettings settings;
  settings.trainer.rollouts = o.rollouts;
  settings.trainer.learning_rate = o.learning_rate;
  settings.trainer.alpha_learning_rate = o.alpha_learning_rate;
  settings.trainer.lambda = o.lambda;
  settings.trainer.signal = algo::PsdSignal::kWeightedBestMatch;  // Section 4.3 for Reacher
  settings.trainer.checkpoint_every = 50;
  settings.seed = o.seed;
  settings.seed_stream = 20;
  settings.checkpoint_dir = o.out_dir + "/checkpoints";
  settings.resume = o.resume;
  settings.jobs = o.jobs;
  settings.on_progress = o.on_progress;
  std::vector<algo::PsdTrainResult> trained = train_psd_runs(env, {runs.begin(), runs.begin() + 2}, settings);
  trained.push_back(train_subdominance_run(env, runs[2], settings, 23));
  // GAIL, RAIL and InfoGAIL* (red / yellow modes)
  const BaselineSettings base = baseline_settings(settings, bc_opt, o.gail_iterations, o.rollouts, 50);
  const BaselineResults baselines = train_baselines(env, demos.trajectories, demos.labels, bc.policy, base);

  ReacherReport rep;
  auto write = [&](const std::string& name, const std::string& text) {
    io::write_file_atomic(o.out_dir + "/" + name, text);
    rep.files.push_back(o.out_dir + "/" + name);
  };
  auto eval_rollouts = [&](const algo::GaussianMlp& p, std::uint64_t stream) {
    return evaluation_rollouts(env, p, o.eval_rollouts, Rng::child(o.seed, 2000 + stream).next_u64());
  };
  LearnerRollouts roll;
  roll.bc = eval_rollouts(bc.policy, 1);
  roll.psd = eval_rollouts(trained[0].best_policy, 2);
  roll.psd_alpha = eval_rollouts(trained[1].best_policy, 3);
  roll.subdominance = eval_rollouts(trained[2].best_policy, 4);
  roll.gail = eval_rollouts(baselines.gail.policy, 5);
  roll.rail = eval_rollouts(baselines.rail.policy, 6);
  roll.infogail = mixture_evaluation_rollouts(env, baselines.infogail.mixture, o.eval_rollouts, Rng::child(o.seed, 2007).next_u64());
  const auto share = [&env](const std::vector<algo::Trajectory>& t) { return red_share(env, t); };
  rep.table = table2_rows(env, demos.trajectories, roll, thetas, share, kPaper);
  write("table2_reacher.csv", table_csv(rep.table, "red_target_fraction"));
  write("table2_reacher.md", table_markdown(rep.table, "red-target rollouts"));
  for (auto& f : write_learner_files(o.out_dir, env, runs, trained, bc.policy, baselines)) rep.files.push_back(std::move(f));
  plot::save_figure(o.out_dir + "/figure_reacher",
                    {path_panel(env, "(a) demonstrations", demos.trajectories), path_panel(env, "(b) behaviour cloning", roll.bc),
                     path_panel(env, "(c) GAIL", roll.gail), path_panel(env, "(d) InfoGAIL*", roll.infogail),
                     path_panel(env, "(e) PSD", roll.psd), path_panel(env, "(f) PSD-alpha*", roll.psd_alpha),
                     path_panel(env, "(g) RAIL", roll.rail), path_panel(env, "(h) subdominance min.", roll.subdominance)},
                    4, 1800, 960);
  for (const char* ext : {".png", ".svg"}) rep.files.push_back(o.out_dir + "/figure_reacher" + ext);
  plot::save_figure(o.out_dir + "/training_curves", learner_curves(runs, trained, baselines), 3, 1800, 900);
  for (const char* ext : {".png", ".svg"}) rep.files.push_back(o.out_dir + "/training_curves" + ext);

  const PolicyRow &d = rep.table[0], &b = rep.table[1], &p = rep.table[5], &a = rep.table[6];
  auto holds = [](bool x) { return x ? "holds" : "does not hold"; };
  std::string s = "# Reacher (Section 4.3): what holds here\n\n";
  s += fmt::format("Seed {}{}; {} evaluation rollouts per policy, {} random reward weights. PSD: {} iterations, PSD-alpha*: {}, "
                   "lr {}, lambda {}, {} rollouts per iteration; GAIL, RAIL and each InfoGAIL* mode: {} iterations.\n\n", o.seed,
                   o.quick ? " (--quick)" : "", o.eval_rollouts, o.num_weights, o.iterations, o.alpha_iterations, o.learning_rate,
                   o.lambda, o.rollouts, o.gail_iterations);
  s += table_markdown(rep.table, "red-target rollouts") + "\n";
  s += fmt::format("- PSD serves both targets in about the demonstrated proportion (red share {:.2f}; demonstrations {:.2f}): {}.\n",
                   p.mode_share, d.mode_share, holds(std::abs(p.mode_share - d.mode_share) < 0.2));
  s += fmt::format("- Its minimum Pareto dominance is far above BC's ({:.3f} vs {:.3f}; PSD-alpha* {:.3f}): {}.\n", p.pareto_min,
                   b.pareto_min, a.pareto_min, holds(p.pareto_min > b.pareto_min + 0.1));
  s += fmt::format("- Its (strict) stochastic-dominance rate is above BC's ({:.3f} vs {:.3f}; PSD-alpha* {:.3f}): {}.\n",
                   p.strict_rate, b.strict_rate, a.strict_rate, holds(p.strict_rate > b.strict_rate));
  s += baseline_claims(rep.table, "red-target share");
  s += "\nOur experts, targets and demonstrations are our own (docs/reacher.md); the paper's values are typed in from its "
       "Table 2 for comparison.\n";
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  s += fmt::format("\nRun time: {:.1f} s.\n", rep.seconds);
  rep.summary = s;
  write("summary.md", s);
  return rep;
}

}  // namespace psd::experiments
