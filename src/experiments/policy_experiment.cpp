// The one runner of the policy-model experiments (Section 4.3, Table 2).
#include "psd/experiments/policy_experiment.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <optional>

#include "policy_baselines.hpp"
#include "policy_runs.hpp"
#include "policy_tables.hpp"
#include "psd/algo/behavior_cloning.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/dominance/stochastic.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

void PolicyExperimentOptions::validate() const {
  if (iterations < 1 || alpha_iterations < 1 || gail_iterations < 1 || rollouts < 1 || eval_rollouts < 1 || num_weights < 1 ||
      seeds < 1)
    throw InvalidArgument("PolicyExperimentOptions: seeds, iterations, alpha_iterations, gail_iterations, rollouts, "
                          "eval_rollouts and num_weights must be >= 1");
  if (jobs < 0) throw InvalidArgument("PolicyExperimentOptions.jobs must be >= 0");
  if (!(learning_rate > 0) || !(alpha_learning_rate > 0) || !(lambda > 0))
    throw InvalidArgument("PolicyExperimentOptions: learning_rate, alpha_learning_rate and lambda must be > 0");
  if (out_dir.empty()) throw InvalidArgument("PolicyExperimentOptions.out_dir is empty");
}

namespace {

std::string training_summary(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  return fmt::format(
      "{}{}; {} evaluation rollouts per policy scored against {} withheld demonstrations (training: {}), {} random "
      "reward weights. PSD: {} iterations, PSD-alpha*: {} (alpha {}, learning rate {}), Adam learning rate {}, lambda {}, {} "
      "rollouts per iteration, {} features; GAIL, RAIL and each InfoGAIL* mode: {} iterations of {} rollouts. Table cells "
      "are means ± standard deviations over the seeds; the figures show seed {}.\n\n",
      o.seeds == 1 ? fmt::format("Seed {}", o.seed) : fmt::format("Seeds {}..{}", o.seed, o.seed + static_cast<std::uint64_t>(o.seeds) - 1),
      o.quick ? " (--quick)" : "", o.eval_rollouts,
      x.withheld.trajectories.size(), x.demos.trajectories.size(), o.num_weights, o.iterations, o.alpha_iterations,
      o.alpha_update == algo::AlphaUpdate::kAscent ? "ascended" : "descended", o.alpha_learning_rate, o.learning_rate, o.lambda,
      o.rollouts, o.standardize_features ? "standardised (K / sigma_k)" : "raw", o.gail_iterations, x.baseline_rollouts, o.seed);
}

// One seed's run: every learner trained and evaluated, its files in `dir`.
struct SeedRun {
  std::vector<PolicyRow> table, noisy;  // noisy: BC and PSD trained on the noisy set
  PolicyExperimentRollouts rollouts;
  std::vector<std::string> files;
  std::vector<plot::Panel> curves;
};

SeedRun run_seed(const PolicyExperiment& x, const PolicyExperimentOptions& o, std::uint64_t seed, const std::string& dir,
                 const std::string& label) {
  const env::Environment& env = *x.env;
  const SampleSet demo_set = env::feature_set(env, x.demos.trajectories, x.demos.labels);
  const SampleSet withheld_set = env::feature_set(env, x.withheld.trajectories, x.withheld.labels);
  Rng weight_rng(seed);
  const Matrix thetas = dominance::random_simplex_weights(o.num_weights, demo_set.num_features(), weight_rng);

  // behaviour cloning: a row of Table 2 and the initial policy of every other learner
  algo::BehaviorCloningOptions bc_opt;
  bc_opt.seed = seed;
  if (o.quick) bc_opt.iterations = x.quick.bc_iterations;
  const auto clone = [&](const Demonstrations& d) {
    return algo::behavior_cloning(d.trajectories, env.observation_size(), env.action_size(), bc_opt);
  };
  const algo::BehaviorCloningResult bc = clone(x.demos);
  std::optional<algo::BehaviorCloningResult> bc_noisy;
  std::optional<SampleSet> noisy_set;
  if (x.noisy) {
    bc_noisy = clone(*x.noisy);
    noisy_set = env::feature_set(env, x.noisy->trajectories, x.noisy->labels);
  }

  // Algorithm 1 on one work queue: PSD, PSD-alpha*, its descent ablation, subdominance minimisation (and PSD on the noisy set)
  const algo::AlphaUpdate ablation =
      o.alpha_update == algo::AlphaUpdate::kAscent ? algo::AlphaUpdate::kDescent : algo::AlphaUpdate::kAscent;
  const SeedStreams& st = x.streams;
  std::vector<PsdRun> runs{
      {"PSD", "psd", &demo_set, &bc.policy, false, o.iterations, st.psd, algo::AlphaUpdate::kAscent, std::nullopt},
      {"PSD-alpha*", "psd_alpha", &demo_set, &bc.policy, true, o.alpha_iterations, st.psd + 1, o.alpha_update, std::nullopt},
      {"PSD-alpha* (ablation: alpha descent)", "psd_alpha_descent", &demo_set, &bc.policy, true, o.alpha_iterations,
       st.psd_alpha_descent, ablation, std::nullopt},
      {"Subdominance minimisation", "subdominance", &demo_set, &bc.policy, false, o.iterations, st.subdominance,
       algo::AlphaUpdate::kAscent, algo::PsdSignal::kAverageSubdominance}};
  if (x.noisy)
    runs.push_back({"PSD (noisy demos)", "psd_noisy", &*noisy_set, &bc_noisy->policy, false, o.iterations, st.psd + 2,
                    algo::AlphaUpdate::kAscent, std::nullopt});
  PsdRunSettings settings;
  settings.trainer.rollouts = o.rollouts;
  settings.trainer.learning_rate = o.learning_rate;
  settings.trainer.alpha_learning_rate = o.alpha_learning_rate;
  settings.trainer.lambda = o.lambda;
  settings.standardize_features = o.standardize_features;
  settings.trainer.signal = x.signal;
  settings.trainer.checkpoint_every = x.checkpoint_every;
  settings.seed = seed;
  settings.checkpoint_dir = dir + "/checkpoints";
  settings.resume = o.resume;
  settings.jobs = o.jobs;
  if (o.on_progress)
    settings.on_progress = [&](const std::string& learner, int done, int total, const std::string& detail) {
      o.on_progress(label + learner, done, total, detail);
    };
  const std::vector<algo::PsdTrainResult> trained = train_psd_runs(env, runs, settings);
  // GAIL, RAIL and InfoGAIL* (per-mode behaviour cloning, then GAIL per mode)
  const BaselineSettings base = baseline_settings(settings, bc_opt, o.gail_iterations, x.baseline_rollouts, x.streams.baselines);
  const BaselineResults baselines = train_baselines(env, x.demos.trajectories, x.demos.labels, bc.policy, base);

  // evaluation on fresh rollouts, each learner with its own stream
  const SeedStreams& s = x.streams;
  const auto eval = [&](const algo::GaussianMlp& p, std::uint64_t stream) {
    return evaluation_rollouts(env, p, o.eval_rollouts, Rng::child(seed, stream).next_u64());
  };
  SeedRun out;
  PolicyExperimentRollouts& roll = out.rollouts;
  roll.bc = eval(bc.policy, s.eval_bc);
  roll.psd = eval(trained[0].best_policy, s.eval_psd);
  roll.psd_alpha = eval(trained[1].best_policy, s.eval_psd_alpha);
  roll.psd_alpha_descent = eval(trained[2].best_policy, s.eval_psd_alpha_descent);
  roll.subdominance = eval(trained[3].best_policy, s.eval_subdominance);
  if (x.noisy) {
    roll.bc_noisy = eval(bc_noisy->policy, s.eval_bc_noisy);
    roll.psd_noisy = eval(trained[4].best_policy, s.eval_psd_noisy);
    for (const auto& [name, t] : {std::pair{"Behavior Cloning (noisy demos)", &roll.bc_noisy}, {"PSD (noisy demos)", &roll.psd_noisy}})
      out.noisy.push_back(evaluate_samples(name, env::feature_set(env, *t), withheld_set, thetas, x.share(*t), x.paper));
  }
  roll.gail = eval(baselines.gail.policy, s.eval_gail);
  roll.rail = eval(baselines.rail.policy, s.eval_rail);
  roll.infogail = mixture_evaluation_rollouts(env, baselines.infogail.mixture, o.eval_rollouts,
                                              Rng::child(seed, s.eval_infogail).next_u64());
  out.table = table2_rows(env, x.demos, x.withheld, roll, thetas, x.share, x.paper);
  out.files = write_learner_files(dir, env, runs, trained, bc.policy, baselines);
  out.curves = learner_curves(runs, trained, baselines);
  return out;
}

// "holds on the mean; on 2 of 3 seeds"
std::string claim_lines(const std::vector<Claim>& mean, const std::vector<std::vector<Claim>>& seeds) {
  std::string s;
  for (std::size_t c = 0; c < mean.size(); ++c) {
    int held = 0;
    for (const auto& seed : seeds) held += seed[c].holds ? 1 : 0;
    s += fmt::format("- {}: {} on the mean; holds on {} of {} seeds.\n", mean[c].text, mean[c].holds ? "holds" : "does not hold",
                     held, seeds.size());
  }
  return s;
}

}  // namespace

PolicyExperimentReport run_policy_experiment(const PolicyExperiment& x, const PolicyExperimentOptions& in) {
  PolicyExperimentOptions o = in;
  o.validate();
  if (!x.env || !x.share || x.demos.trajectories.empty() || x.withheld.trajectories.empty())
    throw InvalidArgument("PolicyExperiment: needs an environment, training and withheld demonstrations and a share function");
  if (o.quick) {
    o.iterations = o.alpha_iterations = x.quick.iterations;
    o.gail_iterations = x.quick.gail_iterations;
    o.eval_rollouts = x.quick.eval_rollouts;
    o.num_weights = x.quick.num_weights;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> features = x.env->feature_names();
  PolicyExperimentReport rep;
  auto write = [&](const std::string& name, const std::string& text) {
    write_file_atomic(o.out_dir + "/" + name, text);
    rep.files.push_back(o.out_dir + "/" + name);
  };
  std::vector<SeedRun> seeds;
  for (int i = 0; i < o.seeds; ++i) {
    const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(i);
    // seed 0's files at the top of out_dir (as a one-seed run), the others in seed_<seed>/
    const std::string dir = i == 0 ? o.out_dir : fmt::format("{}/seed_{}", o.out_dir, seed);
    std::filesystem::create_directories(dir);
    seeds.push_back(run_seed(x, o, seed, dir, o.seeds > 1 ? fmt::format("seed {}: ", seed) : ""));
    rep.per_seed.push_back(seeds.back().table);
    for (auto& f : seeds.back().files) rep.files.push_back(std::move(f));
    if (i > 0) seeds.back().rollouts = {};  // only the first seed's rollouts feed the figures
    // each seed's table as soon as it is done, so that a long run shows its results early
    if (o.seeds > 1) write(fmt::format("table2_{}_seed_{}.csv", x.table_stem, seed), table_csv(rep.per_seed.back(), features, x.share_column));
  }
  rep.table = mean_over_seeds(rep.per_seed);

  // outputs
  write("table2_" + x.table_stem + ".csv", table_csv(rep.table, features, x.share_column));
  write("table2_" + x.table_stem + ".md", table_markdown(rep.table, features, x.share_label));
  if (x.figures)
    for (auto& f : x.figures(o.out_dir, seeds.front().rollouts)) rep.files.push_back(std::move(f));
  const std::vector<plot::Panel>& curves = seeds.front().curves;
  const int columns = std::min<int>(3, static_cast<int>(curves.size()));
  const int rows = (static_cast<int>(curves.size()) + columns - 1) / columns;
  plot::save_figure(o.out_dir + "/training_curves", curves, columns, 600 * columns, 450 * rows);
  for (const char* ext : {".png", ".svg"}) rep.files.push_back(o.out_dir + "/training_curves" + ext);

  // summary: what holds, on the mean and per seed
  std::string sum = "# " + x.title + " (Section 4.3): what holds here\n\n" + training_summary(x, o);
  sum += table_markdown(rep.table, features, x.share_label) + "\n";
  const auto all_claims = [&](const std::vector<PolicyRow>& table) {
    std::vector<Claim> c = x.claims ? x.claims(table) : std::vector<Claim>{};
    for (auto& b : baseline_claims(table, x.share_name)) c.push_back(std::move(b));
    return c;
  };
  std::vector<std::vector<Claim>> per_seed_claims;
  for (const auto& t : rep.per_seed) per_seed_claims.push_back(all_claims(t));
  sum += claim_lines(all_claims(rep.table), per_seed_claims);
  if (x.noisy) {
    std::vector<std::vector<PolicyRow>> noisy;
    for (const auto& s : seeds) noisy.push_back(s.noisy);
    const std::vector<PolicyRow> n = mean_over_seeds(noisy);
    sum += fmt::format("- Noisy training demonstrations (Figure 12), scored against the withheld set: BC min/avg Pareto "
                       "{:.3f}/{:.3f}, PSD {:.3f}/{:.3f}; strict stochastic {:.3f} vs {:.3f} (means over seeds).\n",
                       n[0].pareto_min, n[0].pareto_avg, n[1].pareto_min, n[1].pareto_avg, n[0].strict_rate, n[1].strict_rate);
  }
  sum += "\n" + x.closing_note + "\n";
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sum += fmt::format("\nRun time: {:.1f} s.\n", rep.seconds);
  rep.summary = sum;
  write("summary.md", sum);
  return rep;
}

}  // namespace psd::experiments
