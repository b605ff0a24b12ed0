#include "psd/experiments/readings.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "psd/core/error.hpp"
#include "psd/env/point_bot.hpp"
#include "psd/env/reacher.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/experiments/data_sets.hpp"

namespace psd::experiments {

namespace {

using Apply = std::function<void(ReadingSettings&, const PolicyExperimentOptions&)>;

// a value whose change is a plain assignment of one setting
template <class T>
ReadingValue set_to(std::string name, T ReadingSettings::*field, T value) {
  return {std::move(name), [field, value](ReadingSettings& s, const PolicyExperimentOptions&) { s.*field = value; }};
}
template <class T>
ReadingValue set_evaluation(std::string name, T EvaluationOptions::*field, T value) {
  return {std::move(name), [field, value](ReadingSettings& s, const PolicyExperimentOptions&) { s.evaluation.*field = value; }};
}
ReadingValue keep(std::string name) { return {std::move(name), [](ReadingSettings&, const PolicyExperimentOptions&) {}}; }
// a value that changes one of the environment's keyword options; the demonstrations are drawn again in it
ReadingValue environment_option(std::string name, const char* option, bool value) {
  return {std::move(name), [option, value](ReadingSettings& s, const PolicyExperimentOptions&) {
            s.environment[option] = value;
            s.regenerate_demonstrations = true;
          }};
}

// the table: one row per switch, the headline value first
std::vector<ReadingSwitch> make_catalogue() {
  using algo::AlphaUpdate;
  using algo::ModelSelection;
  const std::string page = "docs/readings.md#";
  return {
      {"demos",
       {set_to("paper-like", &ReadingSettings::data_set, std::string(kPointBotPaperLikeDir)),
        set_to("scripted", &ReadingSettings::data_set, std::string()),
        set_to("calibrated", &ReadingSettings::data_set, std::string(kPointBotCalibratedDir))},
       ReadingScope::kPointBot, "the demonstrations", page + "demos-point-bot-paper-like-scripted-or-calibrated-demonstrations", ""},
      {"episode",
       {keep("goal"),
        {"fixed-horizon",
         [](ReadingSettings& s, const PolicyExperimentOptions&) {
           s.environment["end_at_goal"] = false;
           s.data_set = kPointBotFixedHorizonDir;
         }}},
       ReadingScope::kPointBot, "the environment and its demonstrations",
       page + "episode-point-bot-does-reaching-the-goal-end-the-episode", ""},
      {"goal-test",
       {keep("state"), environment_option("position", "goal_on_state", false)},
       ReadingScope::kPointBot, "the environment and its demonstrations (drawn again)",
       page + "goal-test-start-noise-features-point-bot-pg-broils-environment-where-ours-differed", ""},
      {"start",
       {keep("gaussian"), environment_option("uniform", "gaussian_start", false)},
       ReadingScope::kPointBot, "the environment and its demonstrations (drawn again)",
       page + "goal-test-start-noise-features-point-bot-pg-broils-environment-where-ours-differed", ""},
      {"noise",
       {keep("velocities"), environment_option("state", "noise_on_positions", true)},
       ReadingScope::kPointBot, "the environment and its demonstrations (drawn again)",
       page + "goal-test-start-noise-features-point-bot-pg-broils-environment-where-ours-differed", ""},
      {"features",
       {keep("pre-step"), environment_option("post-step", "pre_step_features", false)},
       ReadingScope::kPointBot, "the environment and its demonstrations (drawn again)",
       page + "goal-test-start-noise-features-point-bot-pg-broils-environment-where-ours-differed", ""},
      {"targets",
       {{"symmetric",
         [](ReadingSettings& s, const PolicyExperimentOptions&) {
           s.environment["layout"] = kReacherPaperLikeLayout;
           s.data_set = kReacherPaperLikeDir;
         }},
        set_to("same-side", &ReadingSettings::data_set, std::string()),
        set_to("same-side-shared-p", &ReadingSettings::data_set, std::string(kReacherSharedPDir))},
       ReadingScope::kReacher, "the environment's targets and the demonstrations",
       page + "targets-reacher-where-the-targets-are-and-the-demonstrations-drawn-for-them", ""},
      {"scoring",
       {keep("withheld"), set_evaluation("training-loo", &EvaluationOptions::scoring, Scoring::kTrainingLeaveOneOut)},
       ReadingScope::kBoth, "the evaluation only", page + "scoring-which-demonstrations-score-the-learners", ""},
      {"theta-features",
       {keep("raw"), set_evaluation("standardized", &EvaluationOptions::theta_features, FeatureScale::kStandardized)},
       ReadingScope::kBoth, "the evaluation only (the claims' strict rate)",
       page + "theta-features-the-scale-of-the-random-reward-weights", ""},
      {"train-features",
       {keep("raw"), set_to("standardized", &ReadingSettings::standardize_features, true)},
       ReadingScope::kBoth, "the Algorithm 1 runs", page + "train-features-the-feature-scale-inside-algorithm-1", ""},
      {"lambda",
       {{"weight", [](ReadingSettings& s, const PolicyExperimentOptions& o) { s.matching_lambda = o.lambda; }},
        {"reciprocal", [](ReadingSettings& s, const PolicyExperimentOptions& o) { s.matching_lambda = 1.0 / o.lambda; }},
        {"per-rollout", [](ReadingSettings& s, const PolicyExperimentOptions& o) { s.matching_lambda = o.lambda * o.rollouts; }}},
       ReadingScope::kBoth, "the Algorithm 1 runs", page + "lambda-what-the-papers-λ-weighs", ""},
      {"eq10-baseline",
       {keep("sum"), set_to("mean", &ReadingSettings::signal, std::optional<algo::PsdSignal>(algo::PsdSignal::kDemoNormalization))},
       ReadingScope::kPointBot, "PSD and PSD-alpha* (eq. 10 as printed, or centred: our correction)",
       page + "eq10-baseline-point-bot-eq-10s-subtracted-term", ""},
      {"alpha-update",
       {keep("ascent"), set_to("descent", &ReadingSettings::alpha_update, AlphaUpdate::kDescent)},
       ReadingScope::kBoth, "PSD-alpha* (the ablation row takes the other)", page + "alpha-update-which-way-psd-α-moves-α",
       "descent"},
      {"alpha-selection",
       {keep("current"), set_to("uniform", &ReadingSettings::alpha_selection, ModelSelection::kReferenceAlpha)},
       ReadingScope::kBoth, "PSD-alpha*'s kept policy (at its own alpha, or at the uniform alpha: our correction)",
       page + "alpha-selection-the-objective-that-picks-the-kept-policy", ""},
      {"infogail-init",
       {keep("all"), set_to("per-mode", &ReadingSettings::infogail_per_mode_init, true)},
       ReadingScope::kBoth, "InfoGAIL* (where its modes' GAIL runs start)",
       page + "infogail-init-where-infogail-starts", ""},
      {"policy-std",
       {keep("state"), set_to("global", &ReadingSettings::policy_std, algo::PolicyStd::kGlobal)},
       ReadingScope::kBoth, "every policy learner (behaviour cloning and every learner that starts from it)",
       page + "policy-std-a-standard-deviation-per-state-or-one-per-action-dimension", ""},
      {"demo-row",
       {keep("as-scored"), set_evaluation("loo", &EvaluationOptions::demo_row, DemoRow::kLeaveOneOut)},
       ReadingScope::kBoth,
       "the evaluation only (the Demonstrations row's Pareto dominance: as the learners are scored, or leave-one-out over "
       "the training demonstrations)",
       page + "demo-row-the-demonstrations-row-apart-from-the-learners", ""},
      {"theta",
       {keep("simplex"), set_evaluation("cube", &EvaluationOptions::theta, ThetaDistribution::kCube)},
       ReadingScope::kBoth,
       "the evaluation only (the random reward weights: uniform on the simplex, or on [0, 1]^K as Def. 3.2 states it)",
       page + "theta-the-distribution-of-the-random-reward-weights", ""},
      {"eval-rollouts",
       {keep("all"), set_evaluation("200", &EvaluationOptions::scored_rollouts, 200)},
       ReadingScope::kBoth, "the evaluation only (each learner scored on all its evaluation rollouts, or on the first 200)",
       page + "eval-rollouts-how-many-rollouts-score-a-learner", ""},
      {"tolerance",
       {keep("0"), set_evaluation("1e-6", &EvaluationOptions::pareto_tolerance, 1e-6)},
       ReadingScope::kBoth,
       "the evaluation only (Pareto dominance exact, or within 1e-6 of each feature's range over the demonstrations compared with)",
       page + "tolerance-exact-feature-comparisons-or-a-tolerance", ""},
  };
}

const ReadingSwitch& find_switch(std::string_view key) {
  for (const ReadingSwitch& s : reading_catalogue())
    if (s.key == key) return s;
  std::vector<std::string> keys;
  for (const ReadingSwitch& s : reading_catalogue()) keys.push_back(s.key);
  throw InvalidArgument(fmt::format("unknown reading '{}' (readings: {})", key, fmt::join(keys, ", ")));
}

const ReadingValue* find_value(const ReadingSwitch& s, std::string_view value) {
  for (const ReadingValue& v : s.values)
    if (v.name == value) return &v;
  return nullptr;
}

bool applies(ReadingScope of, ReadingScope scope) { return of == ReadingScope::kBoth || of == scope; }

const char* scope_name(ReadingScope s) {
  switch (s) {
    case ReadingScope::kPointBot: return env::kPointBotName;
    case ReadingScope::kReacher: return env::kReacherName;
    case ReadingScope::kBoth: break;
  }
  return "both";
}

}  // namespace

std::vector<std::string> ReadingSwitch::value_names() const {
  std::vector<std::string> names;
  for (const ReadingValue& v : values) names.push_back(v.name);
  return names;
}

const std::vector<ReadingSwitch>& reading_catalogue() {
  static const std::vector<ReadingSwitch> c = make_catalogue();
  return c;
}

std::vector<const ReadingSwitch*> reading_switches(ReadingScope scope) {
  std::vector<const ReadingSwitch*> out;
  for (const ReadingSwitch& s : reading_catalogue())
    if (applies(s.scope, scope)) out.push_back(&s);
  return out;
}

void Readings::set(std::string_view key_value) {
  const auto eq = key_value.find('=');
  if (eq == std::string_view::npos) throw InvalidArgument(fmt::format("reading '{}': expected key=value", key_value));
  const ReadingSwitch& s = find_switch(key_value.substr(0, eq));
  const std::string_view value = key_value.substr(eq + 1);
  if (!find_value(s, value))
    throw InvalidArgument(fmt::format("reading {}: '{}' is not one of {}", s.key, value, fmt::join(s.value_names(), ", ")));
  if (value == s.values.front().name) chosen_.erase(s.key);
  else chosen_[s.key] = std::string(value);
}

std::string Readings::get(std::string_view key) const {
  const ReadingSwitch& s = find_switch(key);
  const auto it = chosen_.find(s.key);
  return it == chosen_.end() ? s.values.front().name : it->second;
}

std::string Readings::label() const {
  std::vector<std::string> changed;
  for (const ReadingSwitch& s : reading_catalogue())
    if (const auto it = chosen_.find(s.key); it != chosen_.end()) changed.push_back(s.key + "=" + it->second);
  return changed.empty() ? "headline" : fmt::format("{}", fmt::join(changed, ";"));
}

void Readings::validate(ReadingScope scope) const {
  std::vector<std::string> data_sets, redrawn;  // the changed switches that pick the demonstrations, or draw them again
  const PolicyExperimentOptions defaults;
  for (const ReadingSwitch& s : reading_catalogue()) {
    const auto it = chosen_.find(s.key);
    if (it == chosen_.end()) continue;
    if (!applies(s.scope, scope)) throw InvalidArgument(fmt::format("reading {}: only {} has it", s.key, scope_name(s.scope)));
    ReadingSettings alone;
    find_value(s, it->second)->apply(alone, defaults);
    if (alone.data_set != ReadingSettings{}.data_set) data_sets.push_back(s.key + "=" + it->second);
    if (alone.regenerate_demonstrations) redrawn.push_back(s.key + "=" + it->second);
  }
  if (data_sets.size() > 1)
    throw InvalidArgument(fmt::format("readings {}: each picks the demonstrations; there is no set for both",
                                      fmt::join(data_sets, " and ")));
  if (!data_sets.empty() && !redrawn.empty())
    throw InvalidArgument(fmt::format("readings {} and {}: the first reads a shipped set, the second draws the demonstrations "
                                      "again in its environment; there is no set for both",
                                      data_sets.front(), redrawn.front()));
}

ReadingSettings Readings::settings(const PolicyExperimentOptions& options, ReadingScope scope) const {
  ReadingSettings s;
  for (const ReadingSwitch& w : reading_catalogue())
    if (applies(w.scope, scope)) find_value(w, get(w.key))->apply(s, options);
  return s;
}

Readings all_literal_readings(ReadingScope scope) {
  Readings r;
  for (const ReadingSwitch& s : reading_catalogue())
    if (!s.literal.empty() && applies(s.scope, scope)) r.set(s.key + "=" + s.literal);
  return r;
}

std::string readings_help(ReadingScope scope) {
  std::string s;
  for (const ReadingSwitch* w : reading_switches(scope))
    s += fmt::format("  {}={} (headline {}): {}\n", w->key, fmt::join(w->value_names(), "|"), w->values.front().name, w->acts_on);
  return s;
}

}  // namespace psd::experiments
