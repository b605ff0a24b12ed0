// The environment registry: a list of entries behind a mutex.
#include "psd/experiments/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <deque>
#include <mutex>

#include "psd/core/error.hpp"

namespace psd::experiments {

namespace {

struct Registry {
  std::mutex mutex;
  std::deque<EnvironmentEntry> entries;  // a deque: references stay valid as entries are added
};

Registry& registry() {
  static Registry r;
  return r;
}

}  // namespace

void register_environment(EnvironmentEntry entry) {
  if (entry.id.empty()) throw InvalidArgument("register_environment: the id is empty");
  if (!entry.make) throw InvalidArgument("register_environment " + entry.id + ": no make function");
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const EnvironmentEntry& e : r.entries)
    if (e.id == entry.id) throw InvalidArgument("register_environment: '" + entry.id + "' is registered already");
  r.entries.push_back(std::move(entry));
}

const EnvironmentEntry& find_environment(std::string_view id) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> ids;
  for (const EnvironmentEntry& e : r.entries) {
    if (e.id == id) return e;
    ids.push_back(e.id);
  }
  throw InvalidArgument(fmt::format("no environment '{}' (registered: {})", id, fmt::join(ids, ", ")));
}

std::vector<std::string> environment_ids() {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::string> ids;
  for (const EnvironmentEntry& e : r.entries) ids.push_back(e.id);
  return ids;
}

void GenerateOptions::validate() const {
  if (!experts_dir.empty() && !reuse_experts) throw InvalidArgument("--experts: needs --reuse-experts");
  if (reuse_experts && resume) throw InvalidArgument("--resume: resumes training the experts; --reuse-experts trains none");
  if (paper_like && !end_at_goal) throw InvalidArgument("--paper-like: for --episode goal only (the demonstrator stops at the goal)");
  if (calibrate && !end_at_goal) throw InvalidArgument("--calibrate: for --episode goal only");
  if (!(layout >= 0 && layout < 180)) throw InvalidArgument("--layout: an angle in degrees in (0, 180)");
  if (expert_steps < 1 || checkpoint_every < 0) throw InvalidArgument("--expert-steps: >= 1; --checkpoint-every: >= 0");
  if (!(p_min >= 0 && p_min <= 1 && p_max >= 0 && p_max <= 1)) throw InvalidArgument("--p-max, --p-min: in [0, 1]");
}

GenerateReport generate_environment_data(std::string_view id, const GenerateOptions& options) {
  const EnvironmentEntry& e = find_environment(id);
  if (!e.generate) throw InvalidArgument(fmt::format("{}: has no data generator", id));
  options.validate();
  return e.generate(options);
}

std::unique_ptr<env::Environment> make_environment(std::string_view id, const nlohmann::json& options) {
  if (!options.is_null() && !options.is_object())
    throw InvalidArgument(fmt::format("{}: the options must be a JSON object, got {}", id, options.dump()));
  return find_environment(id).make(options.is_null() ? nlohmann::json::object() : options);
}

PolicyExperimentReport run_environment_experiment(std::string_view id, const PolicyExperimentOptions& options) {
  const EnvironmentEntry& e = find_environment(id);
  if (!e.experiment) throw InvalidArgument(fmt::format("{}: has no policy experiment", id));
  return run_policy_experiment(e.experiment(options), options);
}

}  // namespace psd::experiments
