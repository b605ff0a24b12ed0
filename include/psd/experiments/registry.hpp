#pragma once
// The environments of the policy-model experiments, registered once by id
// (Gymnasium's EnvSpec / register / make): the environment from its keyword
// options, and its experiment (defaults, description, readings). The CLI
// (psd reproduce <id>, psd study table2 --env, psd train --env, psd rollout
// --env), Python (psd.envs.make) and the tests look environments up here;
// docs/environments.md shows how to add one.
#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "psd/env/environment.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/experiments/readings.hpp"

namespace psd::experiments {

struct EnvironmentEntry {
  std::string id;     // "pointbot": the name on the command line, of data/<id>/ and of results/<id>/
  std::string title;  // "Point Bot": in summaries
  std::string help;   // one line for `psd reproduce <id>`
  // The environment with its keyword options (a JSON object; empty: the
  // defaults); InvalidArgument naming an unknown key or a bad value.
  std::function<std::unique_ptr<env::Environment>(const nlohmann::json& options)> make;
  // The policy-model experiment (Table 2's protocol): its default options,
  // and its description under the options' readings with its data read.
  std::function<PolicyExperimentOptions()> defaults;
  std::function<PolicyExperiment(const PolicyExperimentOptions&)> experiment;
  ReadingScope readings = ReadingScope::kBoth;  // the readings it has
  // no demonstrations are made in memory: the run needs data/<id>/demos.csv (or --data)
  bool needs_data_files = false;
};

// Adds an entry; InvalidArgument for an empty id, a duplicate id or a
// missing make. Thread-safe.
void register_environment(EnvironmentEntry entry);

// The entry of `id`; InvalidArgument "no environment 'x' (registered: ...)".
const EnvironmentEntry& find_environment(std::string_view id);

// The ids, in registration order.
std::vector<std::string> environment_ids();

// find_environment(id).make(options).
std::unique_ptr<env::Environment> make_environment(std::string_view id, const nlohmann::json& options = {});

// The policy experiment of `id` under `options`, run and written
// (run_policy_experiment).
PolicyExperimentReport run_environment_experiment(std::string_view id, const PolicyExperimentOptions& options);

// psd's own environments are registered by register_builtin_environments()
// (builtin_environments.hpp, the target psd::environments).

}  // namespace psd::experiments
