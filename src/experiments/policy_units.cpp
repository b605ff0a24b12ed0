// The work units of a policy-model experiment, their assembly on the root,
// and their CBOR encoding.
#include "policy_units.hpp"

#include <nlohmann/json.hpp>
#include <algorithm>
#include <map>

#include "policy_runs.hpp"
#include "psd/experiments/learners.hpp"
#include "policy_tables.hpp"
#include "unit_cache.hpp"
#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/options_json.hpp"
#include "psd/core/sha256.hpp"
#include "psd/core/error.hpp"
#include "psd/dominance/stochastic.hpp"
#include "psd/io/eigen_json.hpp"

namespace psd::experiments {

algo::BehaviorCloningOptions bc_options(const PolicyExperiment& x, const PolicyExperimentOptions& o, std::uint64_t seed) {
  algo::BehaviorCloningOptions bc;
  bc.seed = seed;
  bc.policy_std = o.readings.settings(o, x.readings_scope).policy_std;
  if (o.quick) bc.iterations = x.quick.bc_iterations;
  return bc;
}

PsdRunSettings psd_settings(const LearnerUnit& u) {
  const PolicyExperiment& x = u.experiment;
  const PolicyExperimentOptions& o = u.options;
  const ReadingSettings read = o.readings.settings(o, x.readings_scope);
  PsdRunSettings settings;
  settings.trainer.rollouts = o.rollouts;
  settings.trainer.learning_rate = o.learning_rate;
  settings.trainer.alpha_learning_rate = o.alpha_learning_rate;
  settings.trainer.lambda = read.matching_lambda;
  settings.trainer.selection = read.alpha_selection;
  settings.standardize_features = read.standardize_features;
  settings.trainer.signal = read.signal.value_or(x.signal);
  settings.trainer.checkpoint_every = x.checkpoint_every;
  settings.seed = u.seed;
  settings.checkpoint_dir = u.dir + "/checkpoints";
  settings.live_log_dir = u.dir;  // the learners' progress_*.csv as they train
  settings.resume = o.resume;
  settings.jobs = o.jobs;
  if (o.on_progress)
    settings.on_progress = [&o, label = u.label](const std::string& learner, int done, int total, const std::string& detail) {
      o.on_progress(label + learner, done, total, detail);
    };
  return settings;
}

std::string behavior_cloning_unit(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                                  bool noisy) {
  const Demonstrations& d = noisy ? *x.noisy : x.demos;
  const env::Environment& env = *x.env;
  return algo::behavior_cloning(d.trajectories, env.observation_size(), env.action_size(), bc_options(x, o, plan.seed))
      .policy.to_json();
}

bool runs_noisy_set(const PolicyExperiment& x, const PolicyExperimentOptions& o) { return x.noisy && o.extras; }

LearnerUnit learner_unit_of(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                            const LearnerSpec& learner, const SeedStart* start) {
  LearnerUnit u{x, o, learner, plan.seed, plan.dir, plan.label, plan.figures, nullptr};
  if (start) {
    u.initial = learner.data == LearnerData::kTraining ? &start->bc : (start->bc_noisy ? &*start->bc_noisy : nullptr);
    PSD_ASSERT(u.initial, "learner_unit: " + learner.name + " needs the noisy set's behaviour cloning");
  }
  return u;
}

std::vector<const LearnerSpec*> learners_longest_first(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  std::vector<const LearnerSpec*> order = learners_of_run(x, o);
  std::stable_sort(order.begin(), order.end(),
                   [&](const LearnerSpec* p, const LearnerSpec* q) { return p->work(x, o) > q->work(x, o); });
  return order;
}

LearnerResult learner_unit(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                           const SeedStart& start, const LearnerSpec& learner) {
  LearnerResult r = learner.train(learner_unit_of(x, o, plan, learner, &start));
  if (!plan.figures) r.curves.clear();
  return r;
}

SeedRun assemble_seed(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                      std::map<std::string, LearnerResult>&& learners) {
  const env::Environment& env = *x.env;
  const std::vector<const LearnerSpec*> order = learners_of_run(x, o);
  for (const LearnerSpec* l : order) PSD_ASSERT(learners.count(l->name) == 1, "assemble_seed: " + l->name + " is missing");
  PSD_ASSERT(learners.size() == order.size(), "assemble_seed: a learner that is not a unit of this seed");
  SeedRun out;
  for (const LearnerSpec* l : order) out.rollouts.of[l->name] = std::move(learners.at(l->name).rollouts);
  const SampleSet withheld_set = env::feature_set(env, x.withheld.trajectories, x.withheld.labels);
  const EvaluationOptions evaluation = o.readings.settings(o, x.readings_scope).evaluation;
  Rng weight_rng(plan.seed);
  // the random reward weights: uniform on the simplex (Dirichlet(1)), or (theta=cube) uniform on [0, 1]^K
  Matrix thetas;
  if (evaluation.theta == ThetaDistribution::kSimplex) {
    thetas = dominance::random_simplex_weights(o.num_weights, withheld_set.num_features(), weight_rng);
  } else {
    thetas.resize(o.num_weights, withheld_set.num_features());
    for (Eigen::Index i = 0; i < thetas.rows(); ++i)
      for (Eigen::Index k = 0; k < thetas.cols(); ++k) thetas(i, k) = weight_rng.uniform();
  }
  // each learner scored on the first scored_rollouts of its evaluation rollouts (eval-rollouts=200: an
  // evaluation-only reading, the units and their rollouts are the headline's)
  std::map<std::string, std::vector<env::Trajectory>> scored = out.rollouts.of;
  if (const auto n = static_cast<std::size_t>(evaluation.scored_rollouts); n > 0)
    for (auto& [name, t] : scored)
      if (t.size() > n) t.resize(n);
  // the rows in Table 2's order, each set's apart
  std::vector<const LearnerSpec*> rows = order;
  std::stable_sort(rows.begin(), rows.end(), [](const LearnerSpec* p, const LearnerSpec* q) { return p->row < q->row; });
  std::vector<std::pair<std::string, const std::vector<env::Trajectory>*>> main;
  for (const LearnerSpec* l : rows)
    if (l->data == LearnerData::kTraining) main.emplace_back(l->name, &scored.at(l->name));
    else
      out.noisy.push_back(evaluate_samples(l->name, env::feature_set(env, scored.at(l->name)), withheld_set, thetas,
                                           x.share(scored.at(l->name)), x.paper, evaluation.pareto_tolerance));
  out.table = table2_rows(env, x.demos, x.withheld, main, thetas, x.share, x.paper, evaluation);
  // files and curve panels in unit order (the training-curve figure's panel order)
  for (const LearnerSpec* l : order) {
    LearnerResult& r = learners.at(l->name);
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

// what every unit of a seed reads: the experiment, its data and the seed;
// `encoding` is that of the unit's bytes (LearnerResult's JSON below)
nlohmann::json common_inputs(const PolicyExperiment& x, const SeedPlan& plan) {
  return {{"experiment", x.title}, {"variant", x.variant}, {"demos", demonstrations_hash(x.demos)}, {"seed", plan.seed},
          {"encoding", "files, curves, rollouts"}};
}

}  // namespace

nlohmann::json learner_inputs(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan,
                              const LearnerSpec& learner) {
  const LearnerUnit u = learner_unit_of(x, o, plan, learner, nullptr);
  nlohmann::json k = learner.inputs(u);
  k["learner"] = learner.name;
  // every learner starts from (or is) the seed's behaviour cloning on its data
  k["initial"] = bc_options(x, o, plan.seed);
  if (learner.data == LearnerData::kNoisy) k["initial_demos"] = demonstrations_hash(u.demos());
  k["evaluation"] = {{"rollouts", o.eval_rollouts}, {"seed", u.evaluation_seed()}};
  k["figures"] = plan.figures;  // its curve panels are kept on the figure seed only
  return k;
}

std::string bc_unit_key(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan, bool noisy) {
  nlohmann::json k = common_inputs(x, plan);
  k["unit"] = noisy ? "bc_noisy" : "bc";
  k["bc"] = bc_options(x, o, plan.seed);
  if (noisy) k["noisy_demos"] = demonstrations_hash(*x.noisy);
  return k.dump();
}

std::string unit_key(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedPlan& plan, const LearnerSpec& learner) {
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
