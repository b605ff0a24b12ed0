// One seed of a policy-model experiment, and its CBOR encoding.
#include "policy_seed_run.hpp"

#include <nlohmann/json.hpp>
#include <optional>

#include "policy_runs.hpp"
#include "policy_tables.hpp"
#include "psd/algo/behavior_cloning.hpp"
#include "psd/dominance/stochastic.hpp"
#include "psd/io/eigen_json.hpp"

namespace psd::experiments {

SeedRun run_seed(const PolicyExperiment& x, const PolicyExperimentOptions& o, std::uint64_t seed, const std::string& dir,
                 const std::string& label, bool keep_figure_data) {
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
  out.files = learner_files(env, runs, trained, bc.policy, baselines);
  if (keep_figure_data) {
    out.curves = learner_curves(runs, trained, baselines);
  } else {
    out.rollouts = {};
  }
  return out;
}

}  // namespace psd::experiments

// The encoding: nlohmann's type macros over every struct of a SeedRun.
namespace psd::env {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Trajectory, steps, observations, actions, positions, features, terminated)
}  // namespace psd::env

namespace psd::plot {
NLOHMANN_JSON_SERIALIZE_ENUM(Style, {{Style::kLine, "line"}, {Style::kPoints, "points"}, {Style::kStep, "step"},
                                     {Style::kErrorBars, "error_bars"}})
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Color, r, g, b, alpha)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Series, x, y, error, label, color, style, width, symbol_size)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Segment, x0, y0, x1, y1, color, width)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Cell, x0, y0, x1, y1, fill)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Text, x, y, text, color)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Panel, title, x_label, y_label, x_min, x_max, y_min, y_max, axes, legend, legend_x, legend_y,
                                   cells, segments, series, texts)
}  // namespace psd::plot

namespace psd::experiments {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PolicyStats, pareto_min, pareto_avg, pareto_max, dominance_rate, strict_rate,
                                   strict_rate_standardized, first_order, mode_share)
// PolicyRow extends PolicyStats (nlohmann 3.11.2 has no macro for derived types)
void to_json(nlohmann::json& j, const PolicyRow& r) {
  j = static_cast<const PolicyStats&>(r);
  j["method"] = r.method;
  j["sd"] = r.sd;
  j["seeds"] = r.seeds;
  j["paper"] = {r.paper_min, r.paper_avg, r.paper_max, r.paper_stochastic};
}
void from_json(const nlohmann::json& j, PolicyRow& r) {
  static_cast<PolicyStats&>(r) = j.get<PolicyStats>();
  j.at("method").get_to(r.method);
  j.at("sd").get_to(r.sd);
  j.at("seeds").get_to(r.seeds);
  const auto p = j.at("paper").get<std::vector<double>>();
  r.paper_min = p.at(0);
  r.paper_avg = p.at(1);
  r.paper_max = p.at(2);
  r.paper_stochastic = p.at(3);
}
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TextFile, name, text)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PolicyExperimentRollouts, bc, gail, rail, infogail, psd, psd_alpha, subdominance,
                                   psd_alpha_descent, bc_noisy, psd_noisy)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SeedRun, table, noisy, rollouts, files, curves)

std::string encode(const SeedRun& run) {
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(nlohmann::json(run));
  return {bytes.begin(), bytes.end()};
}

SeedRun decode_seed_run(const std::string& bytes) { return nlohmann::json::from_cbor(bytes).get<SeedRun>(); }

}  // namespace psd::experiments
