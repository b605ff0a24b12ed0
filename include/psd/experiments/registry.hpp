#pragma once
// The environments of the policy-model experiments, registered once by id
// (Gymnasium's EnvSpec / register / make): the environment from its keyword
// options, and its experiment (defaults, description, readings). The CLI
// (psd reproduce <id>, psd study table2 --env, psd train --env, psd rollout
// --env), Python (psd.envs.make) and the tests look environments up here;
// docs/environments.md shows how to add one.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "psd/env/environment.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/experiments/readings.hpp"

namespace psd::experiments {

// What `psd generate <id>` asks of an environment's data generator: the
// shipped data set regenerated into `out` (and, by flag, its calibration
// grids and paper-like set). Fields an environment does not use are ignored
// by it; validate() refuses the combinations none takes.
struct GenerateOptions {
  std::string out;                 // the data folder; empty: data/<id> in the working folder (Point Bot fixed-horizon: data/pointbot/fixed_horizon)
  std::uint64_t seed = 7;          // the demonstrator's (and the SAC experts') seed; the withheld set takes seed + 1
  bool calibrate = false;          // also the generator's calibration grid (docs/reacher.md, docs/readings.md)
  bool paper_like = false;         // docs/data.md's paper-like set, in out/paper_like
  bool end_at_goal = true;         // Point Bot: episodes end at the goal (false: out is the fixed-horizon set)
  // the Reacher
  double layout = 0;               // targets at +-layout degrees (0: the same-side layout)
  int expert_steps = 30000;        // SAC environment steps per expert
  int checkpoint_every = 5000;     // SAC steps between checkpoints in <set>/checkpoints (0: none)
  bool resume = false;             // continue each expert from its checkpoint
  bool reuse_experts = false;      // read the experts instead of training them
  std::string experts_dir;         // the folder they are read from (empty: the output folder)
  double p_max = 1.0, p_min = 0.7;  // the expert probability schedule (ReacherDemoOptions)
  bool per_step = true;             // mixing per step (false: per trajectory)
  bool sampled_expert = true;       // the expert's sampled action (false: its mean)
  // progress of long steps: (what, done, total, detail); done == total at the end of each
  std::function<void(const std::string&, long, long, const std::string&)> on_progress;
  void validate() const;  // InvalidArgument naming the option
};

// What a generator wrote: a line per result for the user, and the files.
struct GenerateReport {
  std::vector<std::string> messages;
  std::vector<std::string> files;
};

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
  // `psd generate <id>`: the shipped data regenerated (empty: none)
  std::function<GenerateReport(const GenerateOptions&)> generate;
};

// Adds an entry; InvalidArgument for an empty id, a duplicate id or a
// missing make. Thread-safe.
void register_environment(EnvironmentEntry entry);

// The entry of `id`; InvalidArgument "no environment 'x' (registered: ...)".
const EnvironmentEntry& find_environment(std::string_view id);

// The ids, in registration order.
std::vector<std::string> environment_ids();

// find_environment(id).generate(options), after options.validate();
// InvalidArgument when the environment has no generator.
GenerateReport generate_environment_data(std::string_view id, const GenerateOptions& options);
// find_environment(id).make(options).
std::unique_ptr<env::Environment> make_environment(std::string_view id, const nlohmann::json& options = {});

// The policy experiment of `id` under `options`, run and written
// (run_policy_experiment).
PolicyExperimentReport run_environment_experiment(std::string_view id, const PolicyExperimentOptions& options);

// psd's own environments are registered by register_builtin_environments()
// (builtin_environments.hpp, the target psd::environments).

}  // namespace psd::experiments
