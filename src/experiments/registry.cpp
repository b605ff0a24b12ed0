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
