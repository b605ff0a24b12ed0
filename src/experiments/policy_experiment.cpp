// The one runner of the policy-model experiments (Section 4.3, Table 2).
#include "psd/experiments/policy_experiment.hpp"

#include <fmt/format.h>

#include <chrono>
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
  if (iterations < 1 || alpha_iterations < 1 || gail_iterations < 1 || rollouts < 1 || eval_rollouts < 1 || num_weights < 1)
    throw InvalidArgument("PolicyExperimentOptions: iterations, alpha_iterations, gail_iterations, rollouts, eval_rollouts "
                          "and num_weights must be >= 1");
  if (jobs < 0) throw InvalidArgument("PolicyExperimentOptions.jobs must be >= 0");
  if (!(learning_rate > 0) || !(alpha_learning_rate > 0) || !(lambda > 0))
    throw InvalidArgument("PolicyExperimentOptions: learning_rate, alpha_learning_rate and lambda must be > 0");
  if (out_dir.empty()) throw InvalidArgument("PolicyExperimentOptions.out_dir is empty");
}

namespace {

std::string training_summary(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  return fmt::format("Seed {}{}; {} evaluation rollouts per policy, {} random reward weights. PSD: {} iterations, PSD-alpha*: "
                     "{}, Adam learning rate {}, lambda {}, {} rollouts per iteration; GAIL, RAIL and each InfoGAIL* mode: {} "
                     "iterations of {} rollouts.\n\n",
                     o.seed, o.quick ? " (--quick)" : "", o.eval_rollouts, o.num_weights, o.iterations, o.alpha_iterations,
                     o.learning_rate, o.lambda, o.rollouts, o.gail_iterations, x.baseline_rollouts);
}

}  // namespace

PolicyExperimentReport run_policy_experiment(const PolicyExperiment& x, const PolicyExperimentOptions& in) {
  PolicyExperimentOptions o = in;
  o.validate();
  if (!x.env || !x.share || x.demos.trajectories.empty())
    throw InvalidArgument("PolicyExperiment: needs an environment, demonstrations and a share function");
  if (o.quick) {
    o.iterations = o.alpha_iterations = x.quick.iterations;
    o.gail_iterations = x.quick.gail_iterations;
    o.eval_rollouts = x.quick.eval_rollouts;
    o.num_weights = x.quick.num_weights;
  }
  const auto start = std::chrono::steady_clock::now();
  const env::Environment& env = *x.env;
  const SampleSet demo_set = env::feature_set(env, x.demos.trajectories, x.demos.labels);
  Rng weight_rng(o.seed);
  const Matrix thetas = dominance::random_simplex_weights(o.num_weights, demo_set.num_features(), weight_rng);

  // behaviour cloning: a row of Table 2 and the initial policy of every other learner
  algo::BehaviorCloningOptions bc_opt;
  bc_opt.seed = o.seed;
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

  // Algorithm 1: PSD, PSD-alpha* (and PSD on the noisy set) side by side, then subdominance minimisation
  std::vector<PsdRun> runs{{"PSD", "psd", &demo_set, &bc.policy, false, o.iterations},
                           {"PSD-alpha*", "psd_alpha", &demo_set, &bc.policy, true, o.alpha_iterations}};
  if (x.noisy) runs.push_back({"PSD (noisy demos)", "psd_noisy", &*noisy_set, &bc_noisy->policy, false, o.iterations});
  PsdRunSettings settings;
  settings.trainer.rollouts = o.rollouts;
  settings.trainer.learning_rate = o.learning_rate;
  settings.trainer.alpha_learning_rate = o.alpha_learning_rate;
  settings.trainer.lambda = o.lambda;
  settings.trainer.signal = x.signal;
  settings.trainer.checkpoint_every = x.checkpoint_every;
  settings.seed = o.seed;
  settings.seed_stream = x.streams.psd;
  settings.checkpoint_dir = o.out_dir + "/checkpoints";
  settings.resume = o.resume;
  settings.jobs = o.jobs;
  settings.on_progress = o.on_progress;
  std::vector<algo::PsdTrainResult> trained = train_psd_runs(env, runs, settings);
  runs.push_back({"Subdominance minimisation", "subdominance", &demo_set, &bc.policy, false, o.iterations});
  trained.push_back(train_subdominance_run(env, runs.back(), settings, x.streams.subdominance));
  const algo::PsdTrainResult& psd = trained[0];
  const algo::PsdTrainResult& psd_alpha = trained[1];
  const algo::PsdTrainResult& subdominance = trained.back();
  // GAIL, RAIL and InfoGAIL* (per-mode behaviour cloning, then GAIL per mode)
  const BaselineSettings base = baseline_settings(settings, bc_opt, o.gail_iterations, x.baseline_rollouts, x.streams.baselines);
  const BaselineResults baselines = train_baselines(env, x.demos.trajectories, x.demos.labels, bc.policy, base);

  // evaluation on fresh rollouts, each learner with its own stream
  const SeedStreams& s = x.streams;
  const auto eval = [&](const algo::GaussianMlp& p, std::uint64_t stream) {
    return evaluation_rollouts(env, p, o.eval_rollouts, Rng::child(o.seed, stream).next_u64());
  };
  PolicyExperimentRollouts roll;
  roll.bc = eval(bc.policy, s.eval_bc);
  roll.psd = eval(psd.best_policy, s.eval_psd);
  roll.psd_alpha = eval(psd_alpha.best_policy, s.eval_psd_alpha);
  if (x.noisy) {
    roll.bc_noisy = eval(bc_noisy->policy, s.eval_bc_noisy);
    roll.psd_noisy = eval(trained[2].best_policy, s.eval_psd_noisy);
  }
  roll.subdominance = eval(subdominance.best_policy, s.eval_subdominance);
  roll.gail = eval(baselines.gail.policy, s.eval_gail);
  roll.rail = eval(baselines.rail.policy, s.eval_rail);
  roll.infogail = mixture_evaluation_rollouts(env, baselines.infogail.mixture, o.eval_rollouts,
                                              Rng::child(o.seed, s.eval_infogail).next_u64());
  PolicyExperimentReport rep;
  rep.table = table2_rows(env, x.demos.trajectories, roll, thetas, x.share, x.paper);

  // outputs
  auto write = [&](const std::string& name, const std::string& text) {
    write_file_atomic(o.out_dir + "/" + name, text);
    rep.files.push_back(o.out_dir + "/" + name);
  };
  write("table2_" + x.table_stem + ".csv", table_csv(rep.table, x.share_column));
  write("table2_" + x.table_stem + ".md", table_markdown(rep.table, x.share_label));
  for (auto& f : write_learner_files(o.out_dir, env, runs, trained, bc.policy, baselines)) rep.files.push_back(std::move(f));
  if (x.figures)
    for (auto& f : x.figures(o.out_dir, roll)) rep.files.push_back(std::move(f));
  const std::vector<plot::Panel> curves = learner_curves(runs, trained, baselines);
  const int columns = std::min<int>(3, static_cast<int>(curves.size()));
  const int rows = (static_cast<int>(curves.size()) + columns - 1) / columns;
  plot::save_figure(o.out_dir + "/training_curves", curves, columns, 600 * columns, 450 * rows);
  for (const char* ext : {".png", ".svg"}) rep.files.push_back(o.out_dir + "/training_curves" + ext);

  // summary: what holds
  std::string sum = "# " + x.title + " (Section 4.3): what holds here\n\n" + training_summary(x, o);
  sum += table_markdown(rep.table, x.share_label) + "\n";
  if (x.claims) sum += x.claims(rep.table);
  sum += baseline_claims(rep.table, x.share_name);
  if (x.noisy) {
    const auto noisy_row = [&](const char* name, const std::vector<env::Trajectory>& t) {
      return evaluate_samples(name, env::feature_set(env, t), *noisy_set, thetas, x.share(t), x.paper);
    };
    const PolicyRow bcn = noisy_row("Behavior Cloning (noisy demos)", roll.bc_noisy);
    const PolicyRow psdn = noisy_row("PSD (noisy demos)", roll.psd_noisy);
    sum += fmt::format("- Noisy demonstrations (Figure 12): BC min/avg Pareto {:.3f}/{:.3f}, PSD {:.3f}/{:.3f}; stochastic {:.3f} "
                       "vs {:.3f}.\n", bcn.pareto_min, bcn.pareto_avg, psdn.pareto_min, psdn.pareto_avg, bcn.dominance_rate,
                       psdn.dominance_rate);
  }
  sum += "\n" + x.closing_note + "\n";
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sum += fmt::format("\nRun time: {:.1f} s.\n", rep.seconds);
  rep.summary = sum;
  write("summary.md", sum);
  return rep;
}

}  // namespace psd::experiments
