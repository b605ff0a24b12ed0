// The work units of a policy-model experiment, their assembly on the root,
// and their CBOR encoding.
#include "policy_units.hpp"

#include <nlohmann/json.hpp>
#include <algorithm>
#include <map>

#include "policy_runs.hpp"
#include "policy_tables.hpp"
#include "unit_cache.hpp"
#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/options_json.hpp"
#include "psd/core/sha256.hpp"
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

// Whether a learner is one Algorithm 1 run.
bool is_psd_run(Learner learner) {
  switch (learner) {
    case Learner::kPsd:
    case Learner::kPsdAlpha:
    case Learner::kPsdAlphaDescent:
    case Learner::kSubdominance:
    case Learner::kPsdNoisy: return true;
    default: return false;
  }
}

// The Algorithm 1 run of `learner` (PSD, PSD-alpha*, its descent ablation,
// subdominance minimisation, PSD on the noisy set); nullopt for the other
// learners. The pointers must outlive the run.
std::optional<PsdRun> psd_run(const PolicyExperiment& x, const PolicyExperimentOptions& o, Learner learner,
                              const SampleSet* demos, const SampleSet* noisy, const algo::GaussianMlp* bc,
                              const algo::GaussianMlp* bc_noisy) {
  const algo::AlphaUpdate update = alpha_update(o.readings.alpha_update);
  const algo::AlphaUpdate ablation = update == algo::AlphaUpdate::kAscent ? algo::AlphaUpdate::kDescent : algo::AlphaUpdate::kAscent;
  const SeedStreams& st = x.streams;
  const auto run = [&](const char* file, const SampleSet* d, const algo::GaussianMlp* init, bool learn_alpha, int iterations,
                       algo::AlphaUpdate a, std::optional<algo::PsdSignal> signal) {
    return PsdRun{to_string(learner), file, d, init, learn_alpha, iterations, st.train(learner), a, signal, st.eval(learner)};
  };
  switch (learner) {
    case Learner::kPsd: return run("psd", demos, bc, false, o.iterations, algo::AlphaUpdate::kAscent, std::nullopt);
    case Learner::kPsdAlpha: return run("psd_alpha", demos, bc, true, o.alpha_iterations, update, std::nullopt);
    case Learner::kPsdAlphaDescent: return run("psd_alpha_descent", demos, bc, true, o.alpha_iterations, ablation, std::nullopt);
    case Learner::kSubdominance:
      return run("subdominance", demos, bc, false, o.iterations, algo::AlphaUpdate::kAscent, algo::PsdSignal::kAverageSubdominance);
    case Learner::kPsdNoisy: return run("psd_noisy", noisy, bc_noisy, false, o.iterations, algo::AlphaUpdate::kAscent, std::nullopt);
    default: return std::nullopt;
  }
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
  settings.live_log_dir = plan.dir;  // the learners' progress_*.csv as they train
  settings.resume = o.resume;
  settings.jobs = o.jobs;
  if (o.on_progress)
    settings.on_progress = [&o, label = plan.label](const std::string& learner, int done, int total, const std::string& detail) {
      o.on_progress(label + learner, done, total, detail);
    };
  return settings;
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

std::vector<Learner> learners_of_seed(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  std::vector<Learner> l{Learner::kPsd, Learner::kPsdAlpha};
  if (o.extras) l.push_back(Learner::kPsdAlphaDescent);
  l.push_back(Learner::kSubdominance);
  if (runs_noisy_set(x, o)) l.push_back(Learner::kPsdNoisy);
  l.insert(l.end(), {Learner::kGail, Learner::kRail, Learner::kInfoGail, Learner::kBehaviorCloning});
  return l;
}

std::vector<Learner> learners_longest_first(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  std::vector<Learner> order{Learner::kInfoGail, Learner::kGail, Learner::kRail};
  // the Algorithm 1 runs by their iteration budgets (PSD-alpha* and its ablation: alpha_iterations)
  std::vector<Learner> psd;
  for (Learner l : learners_of_seed(x, o))
    if (is_psd_run(l)) psd.push_back(l);
  const auto budget = [&](Learner l) {
    return l == Learner::kPsdAlpha || l == Learner::kPsdAlphaDescent ? o.alpha_iterations : o.iterations;
  };
  std::stable_sort(psd.begin(), psd.end(), [&](Learner p, Learner q) { return budget(p) > budget(q); });
  order.insert(order.end(), psd.begin(), psd.end());
  order.push_back(Learner::kBehaviorCloning);  // BC: evaluation rollouts only
  return order;
}

// Whether a learner's training-curve panel is drawn (figure seed only): PSD's and PSD-alpha*'s among the runs.
bool draws_curve(const SeedPlan& plan, Learner learner) {
  return plan.figures && (!is_psd_run(learner) || learner == Learner::kPsd || learner == Learner::kPsdAlpha);
}

LearnerResult learner_unit(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                           const SeedStart& start, Learner learner) {
  const env::Environment& env = *x.env;
  const SeedStreams& s = x.streams;
  const auto eval = [&](const algo::GaussianMlp& p, Learner l) {
    return evaluation_rollouts(env, p, o.eval_rollouts, Rng::child(plan.seed, s.eval(l)).next_u64());
  };
  const PsdRunSettings settings = psd_settings(x, o, plan);
  LearnerResult out;
  if (is_psd_run(learner)) {  // one Algorithm 1 run
    const SampleSet demo_set = env::feature_set(env, x.demos.trajectories, x.demos.labels);
    const std::optional<SampleSet> noisy_set =
        x.noisy ? std::optional<SampleSet>(env::feature_set(env, x.noisy->trajectories, x.noisy->labels)) : std::nullopt;
    const PsdRun run = *psd_run(x, o, learner, &demo_set, noisy_set ? &*noisy_set : nullptr, &start.bc,
                                start.bc_noisy ? &*start.bc_noisy : nullptr);
    PSD_ASSERT(run.demos && run.init, "learner_unit: the noisy set is missing");
    const algo::PsdTrainResult trained = std::move(train_psd_runs(env, {run}, settings).front());
    out.rollouts.push_back(eval(trained.best_policy, learner));
    out.files = {{"progress_" + run.file + ".csv", progress_csv(trained.log, env.feature_names())},
                 {run.file + ".json", trained.best_policy.to_json()}};
    if (draws_curve(plan, learner)) out.curves.push_back(training_curve_panel(run.name, trained.log));
    return out;
  }
  const BaselineSettings base =
      baseline_settings(settings, bc_options(x, o, plan.seed), o.gail_iterations, x.baseline_rollouts, s);
  switch (learner) {
    case Learner::kGail:
    case Learner::kRail: {
      const bool rail = learner == Learner::kRail;
      const algo::GailResult r = train_adversarial(env, x.demos.trajectories, start.bc, base, rail);
      out.rollouts.push_back(eval(r.policy, learner));
      out.files = adversarial_files(env, r, rail);
      if (draws_curve(plan, learner)) out.curves.push_back(gail_curve_panel(rail ? "RAIL" : "GAIL", r.log));
      return out;
    }
    case Learner::kInfoGail: {
      const InfoGailRun r = train_infogail(env, x.demos.trajectories, x.demos.labels, base);
      out.rollouts.push_back(
          mixture_evaluation_rollouts(env, r.result.mixture, o.eval_rollouts, Rng::child(plan.seed, s.eval(learner)).next_u64()));
      out.files = infogail_files(env, r);
      if (draws_curve(plan, learner))
        for (std::size_t m = 0; m < r.result.runs.size(); ++m) out.curves.push_back(gail_curve_panel(r.names[m], r.result.runs[m].log));
      return out;
    }
    case Learner::kBehaviorCloning:  // its evaluation, and the noisy BC's with the noisy set
      out.rollouts.push_back(eval(start.bc, Learner::kBehaviorCloning));
      if (start.bc_noisy) out.rollouts.push_back(eval(*start.bc_noisy, Learner::kBehaviorCloningNoisy));
      out.files = {{"bc.json", start.bc.to_json()}};
      return out;
    default: throw InvalidArgument(std::string("learner_unit: ") + to_string(learner) + " is not a unit of a seed");
  }
}

SeedRun assemble_seed(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                      std::map<Learner, LearnerResult>&& learners) {
  const env::Environment& env = *x.env;
  const std::vector<Learner> order = learners_of_seed(x, o);
  for (Learner l : order) PSD_ASSERT(learners.count(l) == 1, std::string("assemble_seed: ") + to_string(l) + " is missing");
  PSD_ASSERT(learners.size() == order.size(), "assemble_seed: a learner that is not a unit of this seed");
  const auto take = [&](Learner l, std::size_t set = 0) { return std::move(learners.at(l).rollouts.at(set)); };
  SeedRun out;
  PolicyExperimentRollouts& roll = out.rollouts;
  roll.psd = take(Learner::kPsd);
  roll.psd_alpha = take(Learner::kPsdAlpha);
  if (o.extras) roll.psd_alpha_descent = take(Learner::kPsdAlphaDescent);
  roll.subdominance = take(Learner::kSubdominance);
  roll.gail = take(Learner::kGail);
  roll.rail = take(Learner::kRail);
  roll.infogail = take(Learner::kInfoGail);
  roll.bc = take(Learner::kBehaviorCloning);
  const SampleSet withheld_set = env::feature_set(env, x.withheld.trajectories, x.withheld.labels);
  Rng weight_rng(plan.seed);
  // the random reward weights: uniform on the simplex (Dirichlet(1)), or (theta=cube) uniform on [0, 1]^K
  Matrix thetas;
  if (o.readings.theta == ThetaDistribution::kSimplex) {
    thetas = dominance::random_simplex_weights(o.num_weights, withheld_set.num_features(), weight_rng);
  } else {
    thetas.resize(o.num_weights, withheld_set.num_features());
    for (Eigen::Index i = 0; i < thetas.rows(); ++i)
      for (Eigen::Index k = 0; k < thetas.cols(); ++k) thetas(i, k) = weight_rng.uniform();
  }
  // eval-rollouts=200: each learner scored on the first 200 of its evaluation rollouts (an evaluation-only
  // reading: the units, and their rollouts, are the headline's)
  if (o.readings.eval_rollouts == EvaluationRollouts::kFirst200)
    for (std::vector<env::Trajectory>* t : {&roll.bc, &roll.gail, &roll.rail, &roll.infogail, &roll.psd, &roll.psd_alpha,
                                            &roll.subdominance, &roll.psd_alpha_descent})
      if (t->size() > 200) t->resize(200);
  if (runs_noisy_set(x, o)) {
    roll.psd_noisy = take(Learner::kPsdNoisy);
    roll.bc_noisy = take(Learner::kBehaviorCloning, 1);
    for (const auto& [name, t] : {std::pair{to_string(Learner::kBehaviorCloningNoisy), &roll.bc_noisy},
                                  {to_string(Learner::kPsdNoisy), &roll.psd_noisy}})
      out.noisy.push_back(evaluate_samples(name, env::feature_set(env, *t), withheld_set, thetas, x.share(*t), x.paper));
  }
  out.table = table2_rows(env, x.demos, x.withheld, roll, thetas, x.share, x.paper, o.readings.scoring, o.readings.demo_row);
  // files and curve panels in unit order (the training-curve figure's panel order)
  for (Learner l : order) {
    LearnerResult& r = learners.at(l);
    for (auto& f : r.files) out.files.push_back(std::move(f));
    for (auto& c : r.curves) out.curves.push_back(std::move(c));
  }
  if (!plan.figures) out.rollouts = {};
  return out;
}

namespace {

// a SHA-256 of demonstrations' steps, actions, features and labels
std::string demonstrations_hash(const Demonstrations& d) {
  Sha256 h;
  const auto add = [&h](const void* data, std::size_t size) { h.update({static_cast<const char*>(data), size}); };
  for (const env::Trajectory& t : d.trajectories) {
    add(&t.steps, sizeof t.steps);
    add(t.observations.data(), t.observations.size() * sizeof(float));
    add(t.actions.data(), t.actions.size() * sizeof(float));
    add(t.features.data(), static_cast<std::size_t>(t.features.size()) * sizeof(double));
  }
  for (const std::string& l : d.labels) h.update(l + '\n');
  return h.hex();
}

// what every unit of a seed reads: the experiment, its data and the seed
nlohmann::json common_inputs(const PolicyExperiment& x, const SeedPlan& plan) {
  return {{"experiment", x.title}, {"variant", x.variant}, {"demos", demonstrations_hash(x.demos)}, {"seed", plan.seed}};
}

// an evaluation's rollouts: how many, from which seed
nlohmann::json evaluation_inputs(const PolicyExperimentOptions& o, const SeedPlan& plan, std::uint64_t stream) {
  return {{"rollouts", o.eval_rollouts}, {"seed", Rng::child(plan.seed, stream).next_u64()}};
}

// the options of an adversarial run that decide its numbers (not its checkpoint)
nlohmann::json gail_inputs(const algo::GailOptions& g) {
  nlohmann::json j = g;
  j.erase("checkpoint_every");
  return j;
}

}  // namespace

nlohmann::json learner_inputs(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan, Learner learner) {
  const SeedStreams& s = x.streams;
  nlohmann::json k;
  k["learner"] = to_string(learner);
  k["initial"] = bc_options(x, o, plan.seed);  // every learner starts from (or is) the seed's behaviour cloning
  if (is_psd_run(learner)) {
    const SampleSet demo_set = env::feature_set(*x.env, x.demos.trajectories, x.demos.labels);
    std::optional<SampleSet> noisy_set;
    if (learner == Learner::kPsdNoisy) noisy_set = env::feature_set(*x.env, x.noisy->trajectories, x.noisy->labels);
    const PsdRun run = *psd_run(x, o, learner, &demo_set, noisy_set ? &*noisy_set : nullptr, nullptr, nullptr);
    k["trainer"] = algo::psd_trainer_inputs(run_trainer_options(run, psd_settings(x, o, plan)));
    if (learner == Learner::kPsdNoisy) k["noisy_demos"] = demonstrations_hash(*x.noisy);
    k["evaluation"] = evaluation_inputs(o, plan, run.eval_stream);
    k["figures"] = draws_curve(plan, learner);  // its curve panel is part of the unit
    return k;
  }
  const PsdRunSettings settings = psd_settings(x, o, plan);
  const BaselineSettings base = baseline_settings(settings, bc_options(x, o, plan.seed), o.gail_iterations, x.baseline_rollouts, s);
  switch (learner) {
    case Learner::kGail:
    case Learner::kRail:
      k["trainer"] = gail_inputs(adversarial_options(base, learner == Learner::kRail));
      break;
    case Learner::kInfoGail: {
      const algo::OracleInfoGailOptions info = infogail_options(base);
      k["trainer"] = {{"bc", info.bc}, {"gail", gail_inputs(info.gail)}, {"seed", info.seed}};
      break;
    }
    case Learner::kBehaviorCloning:
      if (runs_noisy_set(x, o)) {
        k["noisy_demos"] = demonstrations_hash(*x.noisy);
        k["noisy_evaluation"] = evaluation_inputs(o, plan, s.eval(Learner::kBehaviorCloningNoisy));
      }
      break;
    default: throw InvalidArgument(std::string("unit_key: ") + to_string(learner) + " is not a unit of a seed");
  }
  k["evaluation"] = evaluation_inputs(o, plan, s.eval(learner));
  k["figures"] = draws_curve(plan, learner);
  return k;
}

std::string bc_unit_key(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan, bool noisy) {
  nlohmann::json k = common_inputs(x, plan);
  k["unit"] = noisy ? "bc_noisy" : "bc";
  k["bc"] = bc_options(x, o, plan.seed);
  if (noisy) k["noisy_demos"] = demonstrations_hash(*x.noisy);
  return k.dump();
}

std::string unit_key(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan, Learner learner) {
  nlohmann::json k = common_inputs(x, plan);
  k["unit"] = learner_inputs(x, o, plan, learner);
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
