// The work units of a policy-model experiment, their assembly on the root,
// and their CBOR encoding.
#include "policy_units.hpp"

#include <nlohmann/json.hpp>
#include <numeric>

#include "policy_runs.hpp"
#include "policy_tables.hpp"
#include "unit_cache.hpp"
#include "psd/algo/behavior_cloning.hpp"
#include "psd/core/error.hpp"
#include "psd/dominance/stochastic.hpp"
#include "psd/io/eigen_json.hpp"

namespace psd::experiments {

namespace {

algo::BehaviorCloningOptions bc_options(const PolicyExperiment& x, const PolicyExperimentOptions& o, std::uint64_t seed) {
  algo::BehaviorCloningOptions bc;
  bc.seed = seed;
  if (o.quick) bc.iterations = x.quick.bc_iterations;
  return bc;
}

algo::AlphaUpdate alpha_update(AlphaDirection d) {
  return d == AlphaDirection::kAscent ? algo::AlphaUpdate::kAscent : algo::AlphaUpdate::kDescent;
}

// The Algorithm 1 runs of a seed, in learner order: PSD, PSD-alpha*, its
// descent ablation (extras), subdominance minimisation (and PSD on the noisy
// set, extras). The pointers must outlive the runs.
std::vector<PsdRun> psd_runs(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SampleSet* demos,
                             const SampleSet* noisy, const algo::GaussianMlp* bc, const algo::GaussianMlp* bc_noisy) {
  const algo::AlphaUpdate update = alpha_update(o.readings.alpha_update);
  const algo::AlphaUpdate ablation = update == algo::AlphaUpdate::kAscent ? algo::AlphaUpdate::kDescent : algo::AlphaUpdate::kAscent;
  const SeedStreams& st = x.streams;
  std::vector<PsdRun> runs{
      {to_string(Learner::kPsd), "psd", demos, bc, false, o.iterations, st.train(Learner::kPsd), algo::AlphaUpdate::kAscent,
       std::nullopt, st.eval(Learner::kPsd)},
      {to_string(Learner::kPsdAlpha), "psd_alpha", demos, bc, true, o.alpha_iterations, st.train(Learner::kPsdAlpha), update,
       std::nullopt, st.eval(Learner::kPsdAlpha)}};
  if (o.extras)
    runs.push_back({to_string(Learner::kPsdAlphaDescent), "psd_alpha_descent", demos, bc, true, o.alpha_iterations, st.train(Learner::kPsdAlphaDescent),
                    ablation, std::nullopt, st.eval(Learner::kPsdAlphaDescent)});
  runs.push_back({to_string(Learner::kSubdominance), "subdominance", demos, bc, false, o.iterations, st.train(Learner::kSubdominance),
                  algo::AlphaUpdate::kAscent, algo::PsdSignal::kAverageSubdominance, st.eval(Learner::kSubdominance)});
  if (runs_noisy_set(x, o))
    runs.push_back({to_string(Learner::kPsdNoisy), "psd_noisy", noisy, bc_noisy, false, o.iterations, st.train(Learner::kPsdNoisy),
                    algo::AlphaUpdate::kAscent, std::nullopt, st.eval(Learner::kPsdNoisy)});
  return runs;
}

// The experiment's signal under the eq10-baseline reading.
algo::PsdSignal signal_of(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  if (x.signal == algo::PsdSignal::kDemoNormalization && o.readings.eq10_baseline == Eq10Baseline::kSum)
    return algo::PsdSignal::kDemoNormalizationSum;
  return x.signal;
}

PsdRunSettings psd_settings(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan) {
  PsdRunSettings settings;
  settings.trainer.rollouts = o.rollouts;
  settings.trainer.learning_rate = o.learning_rate;
  settings.trainer.alpha_learning_rate = o.alpha_learning_rate;
  settings.trainer.lambda = o.readings.effective_lambda(o.lambda, o.rollouts);
  settings.trainer.selection = o.readings.alpha_selection == AlphaSelection::kUniform ? algo::ModelSelection::kReferenceAlpha
                                                                                       : algo::ModelSelection::kCurrentAlpha;
  settings.standardize_features = o.readings.train_features == FeatureScale::kStandardized;
  settings.trainer.signal = signal_of(x, o);
  settings.trainer.checkpoint_every = x.checkpoint_every;
  settings.seed = plan.seed;
  settings.checkpoint_dir = plan.dir + "/checkpoints";
  settings.resume = o.resume;
  settings.jobs = o.jobs;
  if (o.on_progress)
    settings.on_progress = [&o, label = plan.label](const std::string& learner, int done, int total, const std::string& detail) {
      o.on_progress(label + learner, done, total, detail);
    };
  return settings;
}

int num_psd_runs(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  return 3 + (o.extras ? 1 : 0) + (runs_noisy_set(x, o) ? 1 : 0);
}

}  // namespace

std::string behavior_cloning_unit(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                                  bool noisy) {
  const Demonstrations& d = noisy ? *x.noisy : x.demos;
  const env::Environment& env = *x.env;
  return algo::behavior_cloning(d.trajectories, env.observation_size(), env.action_size(), bc_options(x, o, plan.seed))
      .policy.to_json();
}

bool runs_noisy_set(const PolicyExperiment& x, const PolicyExperimentOptions& o) { return x.noisy && o.extras; }

// learners of a seed: the Algorithm 1 runs, then GAIL, RAIL, InfoGAIL*, BC
int learners_per_seed(const PolicyExperiment& x, const PolicyExperimentOptions& o) { return num_psd_runs(x, o) + 4; }

std::vector<int> learners_longest_first(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  const int runs = num_psd_runs(x, o);
  std::vector<int> order{runs + 2, runs, runs + 1};  // InfoGAIL*, GAIL, RAIL
  // the Algorithm 1 runs by their iteration budgets (PSD-alpha* and its ablation: alpha_iterations)
  std::vector<int> psd(static_cast<std::size_t>(runs));
  std::iota(psd.begin(), psd.end(), 0);
  const auto budget = [&](int r) { return r == 1 || (r == 2 && o.extras) ? o.alpha_iterations : o.iterations; };
  std::stable_sort(psd.begin(), psd.end(), [&](int p, int q) { return budget(p) > budget(q); });
  order.insert(order.end(), psd.begin(), psd.end());
  order.push_back(runs + 3);  // BC: evaluation rollouts only
  return order;
}

LearnerResult learner_unit(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                           const SeedStart& start, int learner) {
  const env::Environment& env = *x.env;
  const SeedStreams& s = x.streams;
  const auto eval = [&](const algo::GaussianMlp& p, std::uint64_t stream) {
    return evaluation_rollouts(env, p, o.eval_rollouts, Rng::child(plan.seed, stream).next_u64());
  };
  const PsdRunSettings settings = psd_settings(x, o, plan);
  const int runs = num_psd_runs(x, o);
  LearnerResult out;
  if (learner < runs) {  // one Algorithm 1 run
    const SampleSet demo_set = env::feature_set(env, x.demos.trajectories, x.demos.labels);
    const std::optional<SampleSet> noisy_set =
        x.noisy ? std::optional<SampleSet>(env::feature_set(env, x.noisy->trajectories, x.noisy->labels)) : std::nullopt;
    const std::vector<PsdRun> all =
        psd_runs(x, o, &demo_set, noisy_set ? &*noisy_set : nullptr, &start.bc, start.bc_noisy ? &*start.bc_noisy : nullptr);
    const PsdRun& run = all[static_cast<std::size_t>(learner)];
    const algo::PsdTrainResult trained = std::move(train_psd_runs(env, {run}, settings).front());
    out.rollouts.push_back(eval(trained.best_policy, run.eval_stream));
    out.files = {{"progress_" + run.file + ".csv", progress_csv(trained.log, env.feature_names())},
                 {run.file + ".json", trained.best_policy.to_json()}};
    if (plan.figures && learner < 2) out.curves.push_back(training_curve_panel(run.name, trained.log));
    return out;
  }
  const BaselineSettings base =
      baseline_settings(settings, bc_options(x, o, plan.seed), o.gail_iterations, x.baseline_rollouts, s);
  if (learner == runs || learner == runs + 1) {  // GAIL, RAIL
    const bool rail = learner == runs + 1;
    const algo::GailResult r = train_adversarial(env, x.demos.trajectories, start.bc, base, rail);
    out.rollouts.push_back(eval(r.policy, s.eval(rail ? Learner::kRail : Learner::kGail)));
    out.files = adversarial_files(env, r, rail);
    if (plan.figures) out.curves.push_back(gail_curve_panel(rail ? "RAIL" : "GAIL", r.log));
    return out;
  }
  if (learner == runs + 2) {  // InfoGAIL*
    const InfoGailRun r = train_infogail(env, x.demos.trajectories, x.demos.labels, base);
    out.rollouts.push_back(
        mixture_evaluation_rollouts(env, r.result.mixture, o.eval_rollouts, Rng::child(plan.seed, s.eval(Learner::kInfoGail)).next_u64()));
    out.files = infogail_files(env, r);
    if (plan.figures)
      for (std::size_t m = 0; m < r.result.runs.size(); ++m) out.curves.push_back(gail_curve_panel(r.names[m], r.result.runs[m].log));
    return out;
  }
  PSD_ASSERT(learner == runs + 3, "learner_unit: learner index out of range");
  out.rollouts.push_back(eval(start.bc, s.eval(Learner::kBehaviorCloning)));
  if (start.bc_noisy) out.rollouts.push_back(eval(*start.bc_noisy, s.eval(Learner::kBehaviorCloningNoisy)));
  out.files = {{"bc.json", start.bc.to_json()}};
  return out;
}

SeedRun assemble_seed(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                      std::vector<LearnerResult>&& learners) {
  const env::Environment& env = *x.env;
  const int runs = num_psd_runs(x, o);
  PSD_ASSERT(static_cast<int>(learners.size()) == learners_per_seed(x, o), "assemble_seed: a learner is missing");
  const auto take = [&](int learner, std::size_t set = 0) { return std::move(learners[static_cast<std::size_t>(learner)].rollouts.at(set)); };
  SeedRun out;
  PolicyExperimentRollouts& roll = out.rollouts;
  // the Algorithm 1 runs by name, in the order of psd_runs()
  const std::vector<PsdRun> order = psd_runs(x, o, nullptr, nullptr, nullptr, nullptr);
  const auto run_index = [&](const std::string& file) {
    for (std::size_t r = 0; r < order.size(); ++r)
      if (order[r].file == file) return static_cast<int>(r);
    return -1;
  };
  roll.psd = take(run_index("psd"));
  roll.psd_alpha = take(run_index("psd_alpha"));
  if (o.extras) roll.psd_alpha_descent = take(run_index("psd_alpha_descent"));
  roll.subdominance = take(run_index("subdominance"));
  roll.gail = take(runs);
  roll.rail = take(runs + 1);
  roll.infogail = take(runs + 2);
  roll.bc = take(runs + 3);
  const SampleSet withheld_set = env::feature_set(env, x.withheld.trajectories, x.withheld.labels);
  Rng weight_rng(plan.seed);
  const Matrix thetas = dominance::random_simplex_weights(o.num_weights, withheld_set.num_features(), weight_rng);
  if (runs_noisy_set(x, o)) {
    roll.psd_noisy = take(run_index("psd_noisy"));
    roll.bc_noisy = take(runs + 3, 1);
    for (const auto& [name, t] : {std::pair{to_string(Learner::kBehaviorCloningNoisy), &roll.bc_noisy},
                                  {to_string(Learner::kPsdNoisy), &roll.psd_noisy}})
      out.noisy.push_back(evaluate_samples(name, env::feature_set(env, *t), withheld_set, thetas, x.share(*t), x.paper));
  }
  out.table = table2_rows(env, x.demos, x.withheld, roll, thetas, x.share, x.paper, o.readings.scoring);
  for (auto& l : learners) {
    for (auto& f : l.files) out.files.push_back(std::move(f));
    for (auto& c : l.curves) out.curves.push_back(std::move(c));
  }
  if (!plan.figures) out.rollouts = {};
  return out;
}

namespace {

// Bumped whenever a change to the learners or their evaluation changes a
// unit's bytes for the same inputs, so that old cached units are not read.
constexpr int kUnitFormat = 1;

std::string bytes_of(const void* data, std::size_t size) { return {static_cast<const char*>(data), size}; }

// a hash of demonstrations' steps, actions, features and labels
std::string demonstrations_hash(const Demonstrations& d) {
  std::string b;
  for (const env::Trajectory& t : d.trajectories) {
    b += bytes_of(&t.steps, sizeof t.steps);
    b += bytes_of(t.observations.data(), t.observations.size() * sizeof(float));
    b += bytes_of(t.actions.data(), t.actions.size() * sizeof(float));
    b += bytes_of(t.features.data(), static_cast<std::size_t>(t.features.size()) * sizeof(double));
  }
  for (const std::string& l : d.labels) b += l + '\n';
  return hash_hex(b);
}

nlohmann::json common_key(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan) {
  nlohmann::json k;
  k["format"] = kUnitFormat;
  k["experiment"] = x.title;
  k["variant"] = x.variant;
  k["demos"] = demonstrations_hash(x.demos);
  k["seed"] = plan.seed;
  k["quick"] = o.quick;
  k["bc_iterations"] = bc_options(x, o, plan.seed).iterations;
  k["eval_rollouts"] = o.eval_rollouts;
  return k;
}

}  // namespace

std::string bc_unit_key(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan, bool noisy) {
  nlohmann::json k = common_key(x, o, plan);
  k["unit"] = noisy ? "bc_noisy" : "bc";
  if (noisy) k["noisy_demos"] = demonstrations_hash(*x.noisy);
  return k.dump();
}

std::string unit_key(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan, int learner) {
  nlohmann::json k = common_key(x, o, plan);
  const SeedStreams& s = x.streams;
  const int runs = num_psd_runs(x, o);
  if (learner < runs) {
    const PsdRun run = psd_runs(x, o, nullptr, nullptr, nullptr, nullptr)[static_cast<std::size_t>(learner)];
    const PsdRunSettings settings = psd_settings(x, o, plan);
    const algo::PsdTrainerOptions& t = settings.trainer;
    k["unit"] = run.file;
    if (run.file == "psd_noisy") k["noisy_demos"] = demonstrations_hash(*x.noisy);
    k["iterations"] = run.iterations;
    k["stream"] = run.stream;
    k["eval_stream"] = run.eval_stream;
    k["learn_alpha"] = run.learn_alpha;
    k["signal"] = algo::to_string(run.signal ? *run.signal : t.signal);
    k["rollouts"] = t.rollouts;
    k["learning_rate"] = t.learning_rate;
    k["margin"] = t.margin;
    if (k["signal"] != "average-subdominance") k["lambda"] = t.lambda;  // the independent coupling reads no lambda
    k["standardize_features"] = settings.standardize_features;
    if (run.learn_alpha) {
      k["alpha_update"] = run.alpha_update == algo::AlphaUpdate::kAscent ? "ascent" : "descent";
      k["alpha_learning_rate"] = t.alpha_learning_rate;
      k["alpha_floor"] = t.alpha_floor;
      k["selection"] = t.selection == algo::ModelSelection::kReferenceAlpha ? "uniform" : "current";
    }
    k["figures"] = plan.figures && learner < 2;  // its curve panel is part of the unit
    return k.dump();
  }
  const char* names[] = {"gail", "rail", "infogail", "bc_eval"};
  k["unit"] = names[learner - runs];
  if (learner < runs + 3) {
    k["gail_iterations"] = o.gail_iterations;
    k["baseline_rollouts"] = x.baseline_rollouts;
    const Learner baseline = learner == runs ? Learner::kGail : learner == runs + 1 ? Learner::kRail : Learner::kInfoGail;
    k["baseline_stream"] = s.train(baseline);
    k["eval_stream"] = s.eval(baseline);
    k["figures"] = plan.figures;
  } else {
    k["eval_stream"] = s.eval(Learner::kBehaviorCloning);
    k["noisy"] = runs_noisy_set(x, o);
    if (runs_noisy_set(x, o)) {
      k["noisy_demos"] = demonstrations_hash(*x.noisy);
      k["eval_stream_noisy"] = s.eval(Learner::kBehaviorCloningNoisy);
    }
  }
  return k.dump();
}

}  // namespace psd::experiments

// The encoding: nlohmann's type macros over every struct of a learner's result.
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

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TextFile, name, text)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(LearnerResult, files, curves, rollouts)

std::string encode(const LearnerResult& result) {
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(nlohmann::json(result));
  return {bytes.begin(), bytes.end()};
}

LearnerResult decode_learner_result(const std::string& bytes) { return nlohmann::json::from_cbor(bytes).get<LearnerResult>(); }

}  // namespace psd::experiments
