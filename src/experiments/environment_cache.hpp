#pragma once
// Internal: one environment object per set of options, kept for the
// program's life, since experiments hold references to them
// (pointbot_environment, reacher_environment). Thread-safe.
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

namespace psd::experiments::detail {

// The Env made by make(options) the first time these options (as JSON; null
// counts as {}) are asked for, the same object every later time.
template <class Env, class Make>
const Env& cached_environment(const nlohmann::json& options, const Make& make) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<Env>> made;
  const std::lock_guard<std::mutex> lock(mutex);
  const nlohmann::json given = options.is_null() ? nlohmann::json::object() : options;
  std::unique_ptr<Env>& env = made[given.dump()];
  if (!env) env = make(given);
  return *env;
}

}  // namespace psd::experiments::detail
