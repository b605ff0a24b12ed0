#pragma once
// The learners' options as JSON, through nlohmann's type macros: the one
// written form of each options struct, for config.json (what a run resolved)
// and for the experiments' unit cache keys (what a unit read). Keys are the
// fields' names; enums are the words their parse_* functions take. Only what
// decides a learner's numbers is written: checkpoint and resume paths, the
// communicator and callbacks are where a run is, not what it computes.
// Reading fills the fields a JSON object has and keeps the defaults of the
// others (nlohmann's _WITH_DEFAULT macros); a wrong type is nlohmann's
// type_error naming the key.
#include <nlohmann/json.hpp>

#include <string>
#include <utility>

#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/common/psd_signal.hpp"
#include "psd/algo/gail.hpp"
#include "psd/algo/infogail_oracle.hpp"
#include "psd/algo/ppo.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/core/error.hpp"
#include "psd/io/eigen_json.hpp"

namespace psd::algo {

// The enums as their words. Unlike NLOHMANN_JSON_SERIALIZE_ENUM, which reads
// an unknown word as the first value, an unknown word is InvalidArgument
// listing the words.
namespace options_json_detail {
template <class E, std::size_t N>
void write(nlohmann::json& j, E value, const std::pair<E, const char*> (&words)[N]) {
  for (const auto& [e, w] : words)
    if (e == value) j = w;
}
template <class E, std::size_t N>
void read(const nlohmann::json& j, E& value, const std::pair<E, const char*> (&words)[N], const char* what) {
  std::string list;
  for (const auto& [e, w] : words) {
    if (j.is_string() && j.get<std::string>() == w) {
      value = e;
      return;
    }
    list += std::string(list.empty() ? "" : ", ") + w;
  }
  throw InvalidArgument(std::string(what) + ": expected one of " + list + ", got " + j.dump());
}
inline constexpr std::pair<PsdSignal, const char*> kSignals[] = {{PsdSignal::kDemoNormalization, "demo-normalization"},
                                                                 {PsdSignal::kWeightedBestMatch, "weighted-best-match"},
                                                                 {PsdSignal::kAverageSubdominance, "average-subdominance"},
                                                                 {PsdSignal::kDemoNormalizationSum, "demo-normalization-sum"}};
inline constexpr std::pair<AlphaUpdate, const char*> kUpdates[] = {{AlphaUpdate::kAscent, "ascent"},
                                                                   {AlphaUpdate::kDescent, "descent"}};
inline constexpr std::pair<ModelSelection, const char*> kSelections[] = {{ModelSelection::kReferenceAlpha, "uniform"},
                                                                         {ModelSelection::kCurrentAlpha, "current"}};
inline constexpr std::pair<PolicyStd, const char*> kPolicyStds[] = {{PolicyStd::kGlobal, "global"},
                                                                    {PolicyStd::kState, "state"}};
inline constexpr std::pair<GailCost, const char*> kCosts[] = {{GailCost::kLogD, "log-d"}, {GailCost::kLogit, "logit"}};
}  // namespace options_json_detail

inline void to_json(nlohmann::json& j, PsdSignal e) { options_json_detail::write(j, e, options_json_detail::kSignals); }
inline void from_json(const nlohmann::json& j, PsdSignal& e) { options_json_detail::read(j, e, options_json_detail::kSignals, "signal"); }
inline void to_json(nlohmann::json& j, AlphaUpdate e) { options_json_detail::write(j, e, options_json_detail::kUpdates); }
inline void from_json(const nlohmann::json& j, AlphaUpdate& e) {
  options_json_detail::read(j, e, options_json_detail::kUpdates, "alpha_update");
}
inline void to_json(nlohmann::json& j, ModelSelection e) { options_json_detail::write(j, e, options_json_detail::kSelections); }
inline void from_json(const nlohmann::json& j, ModelSelection& e) {
  options_json_detail::read(j, e, options_json_detail::kSelections, "selection");
}
inline void to_json(nlohmann::json& j, PolicyStd e) { options_json_detail::write(j, e, options_json_detail::kPolicyStds); }
inline void from_json(const nlohmann::json& j, PolicyStd& e) {
  options_json_detail::read(j, e, options_json_detail::kPolicyStds, "policy_std");
}
inline void to_json(nlohmann::json& j, GailCost e) { options_json_detail::write(j, e, options_json_detail::kCosts); }
inline void from_json(const nlohmann::json& j, GailCost& e) { options_json_detail::read(j, e, options_json_detail::kCosts, "cost"); }

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(PsdTrainerOptions, iterations, rollouts, learning_rate, margin, lambda, signal,
                                                learn_alpha, alpha_learning_rate, alpha_floor, alpha_update, selection,
                                                feature_scale, seed, checkpoint_every)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(BehaviorCloningOptions, iterations, batch_size, learning_rate, hidden,
                                                initial_std, policy_std, seed)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(PpoOptions, policy_learning_rate, value_learning_rate, clip_ratio, gamma,
                                                gae_lambda, policy_epochs, target_kl, value_epochs, value_warmup_epochs,
                                                value_hidden)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(GailOptions, iterations, rollouts, ppo, discriminator_hidden,
                                                discriminator_learning_rate, discriminator_steps, cost, cvar_weight,
                                                cvar_alpha, absorbing_states, seed, checkpoint_every)
// (jobs, checkpoint_dir and resume: where and how fast, not what)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(OracleInfoGailOptions, bc, gail, seed)

// The options of an Algorithm 1 run that decide its numbers, as JSON: every
// field above, less those the run does not read (alpha's learning rate,
// floor, direction and the model selection without learn_alpha; lambda for
// average-subdominance, which solves no matching). Two runs with equal
// inputs JSON, equal demonstrations and an equal initial policy compute the
// same numbers.
inline nlohmann::json psd_trainer_inputs(const PsdTrainerOptions& t) {
  nlohmann::json j = t;
  if (!t.learn_alpha)
    for (const char* key : {"alpha_learning_rate", "alpha_floor", "alpha_update", "selection"}) j.erase(key);
  if (t.signal == PsdSignal::kAverageSubdominance) j.erase("lambda");
  j.erase("checkpoint_every");  // where the run can resume, not what it computes
  return j;
}

}  // namespace psd::algo
