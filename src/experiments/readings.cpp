#include "psd/experiments/readings.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>

#include "psd/core/error.hpp"
#include "psd/env/point_bot.hpp"
#include "psd/env/reacher.hpp"

namespace psd::experiments {

namespace {

// A switch of the catalogue with its field: the value's index read and set.
struct Binding {
  ReadingSwitch info;
  std::function<int(const Readings&)> get;
  std::function<void(Readings&, int)> set;
};

template <class Enum>
Binding bind(ReadingSwitch info, Enum Readings::*field) {
  return {std::move(info), [field](const Readings& r) { return static_cast<int>(r.*field); },
          [field](Readings& r, int v) { r.*field = static_cast<Enum>(v); }};
}

const std::vector<Binding>& bindings() {
  static const std::vector<Binding> b{
      bind({"episode", {"goal", "fixed-horizon"}, ReadingScope::kPointBot, "the environment and its demonstrations", ""},
           &Readings::episode),
      bind({"demos", {"scripted", "calibrated"}, ReadingScope::kPointBot, "the demonstrations", ""}, &Readings::pointbot_demos),
      bind({"expert-p", {"schedule", "shared"}, ReadingScope::kReacher, "the demonstrations", "shared"}, &Readings::expert_p),
      bind({"scoring", {"withheld", "training-loo"}, ReadingScope::kBoth, "the evaluation only", ""}, &Readings::scoring),
      bind({"theta-features", {"raw", "standardized"}, ReadingScope::kBoth, "the evaluation only (the claims' strict rate)", ""},
           &Readings::theta_features),
      bind({"train-features", {"raw", "standardized"}, ReadingScope::kBoth, "the Algorithm 1 runs", ""},
           &Readings::train_features),
      bind({"lambda", {"weight", "reciprocal", "per-rollout"}, ReadingScope::kBoth, "the Algorithm 1 runs", ""},
           &Readings::lambda),
      bind({"eq10-baseline", {"mean", "sum"}, ReadingScope::kPointBot, "PSD and PSD-alpha* (eq. 10)", "sum"},
           &Readings::eq10_baseline),
      bind({"alpha-update", {"ascent", "descent"}, ReadingScope::kBoth, "PSD-alpha* (the ablation row takes the other)",
            "descent"},
           &Readings::alpha_update),
      bind({"alpha-selection", {"uniform", "current"}, ReadingScope::kBoth, "PSD-alpha*'s kept policy", "current"},
           &Readings::alpha_selection),
      bind({"demo-row", {"as-scored", "loo"}, ReadingScope::kBoth,
            "the evaluation only (the Demonstrations row's Pareto dominance: as the learners are scored, or leave-one-out over "
            "the training demonstrations)",
            ""},
           &Readings::demo_row),
      bind({"theta", {"simplex", "cube"}, ReadingScope::kBoth,
            "the evaluation only (the random reward weights: uniform on the simplex, or on [0, 1]^K as Def. 3.2 states it)", ""},
           &Readings::theta),
      bind({"eval-rollouts", {"all", "200"}, ReadingScope::kBoth,
            "the evaluation only (each learner scored on all its evaluation rollouts, or on the first 200)", ""},
           &Readings::eval_rollouts),
  };
  return b;
}

const Binding& binding(std::string_view key) {
  for (const Binding& b : bindings())
    if (b.info.key == key) return b;
  std::vector<std::string> keys;
  for (const Binding& b : bindings()) keys.push_back(b.info.key);
  throw InvalidArgument(fmt::format("unknown reading '{}' (readings: {})", key, fmt::join(keys, ", ")));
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

const std::vector<ReadingSwitch>& reading_catalogue() {
  static const std::vector<ReadingSwitch> c = [] {
    std::vector<ReadingSwitch> out;
    for (const Binding& b : bindings()) out.push_back(b.info);
    return out;
  }();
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
  const Binding& b = binding(key_value.substr(0, eq));
  const std::string_view value = key_value.substr(eq + 1);
  const auto it = std::find(b.info.values.begin(), b.info.values.end(), value);
  if (it == b.info.values.end())
    throw InvalidArgument(fmt::format("reading {}: '{}' is not one of {}", b.info.key, value, fmt::join(b.info.values, ", ")));
  b.set(*this, static_cast<int>(it - b.info.values.begin()));
}

std::string Readings::get(std::string_view key) const {
  const Binding& b = binding(key);
  return b.info.values[static_cast<std::size_t>(b.get(*this))];
}

std::string Readings::label() const {
  std::vector<std::string> changed;
  for (const Binding& b : bindings())
    if (b.get(*this) != 0) changed.push_back(b.info.key + "=" + b.info.values[static_cast<std::size_t>(b.get(*this))]);
  return changed.empty() ? "headline" : fmt::format("{}", fmt::join(changed, ";"));
}

void Readings::validate(ReadingScope scope) const {
  for (const Binding& b : bindings())
    if (b.get(*this) != 0 && !applies(b.info.scope, scope))
      throw InvalidArgument(fmt::format("reading {}: only {} has it", b.info.key, scope_name(b.info.scope)));
  if (pointbot_demos == PointBotDemos::kCalibrated && episode != Episode::kGoal)
    throw InvalidArgument("reading demos=calibrated: calibrated for episode=goal only");
}

double Readings::effective_lambda(double paper_lambda, int rollouts) const {
  switch (lambda) {
    case LambdaMeaning::kWeight: return paper_lambda;
    case LambdaMeaning::kReciprocal: return 1.0 / paper_lambda;
    case LambdaMeaning::kPerRollout: return paper_lambda * rollouts;
  }
  return paper_lambda;
}

Readings all_literal_readings(ReadingScope scope) {
  Readings r;
  for (const Binding& b : bindings())
    if (!b.info.literal.empty() && applies(b.info.scope, scope)) r.set(b.info.key + "=" + b.info.literal);
  return r;
}

std::string readings_help(ReadingScope scope) {
  std::string s;
  for (const ReadingSwitch* w : reading_switches(scope))
    s += fmt::format("  {}={} (headline {}): {}\n", w->key, fmt::join(w->values, "|"), w->values.front(), w->acts_on);
  return s;
}

}  // namespace psd::experiments
