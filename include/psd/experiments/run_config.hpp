#pragma once
// config.json: the description a run leaves beside its outputs, and reads
// back to rerun it (psd reproduce --config, psd train --config). It holds
// the options as given (read back whole: the flags of a rerun override
// them), the readings, the seeds, every data file read with its SHA-256, the
// resolved options of every learner, the psd version and the build
// fingerprint of the code (docs/configuration.md).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "psd/experiments/lava_world.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/experiments/readings.hpp"
#include "psd/experiments/train.hpp"

namespace psd::experiments {

// The format's name, the value of config.json's "format" key.
inline constexpr const char* kConfigFormat = "psd-run-config-1";

// Readings as {"key": "value", ...} over the whole catalogue; reading back
// sets each key given (InvalidArgument naming an unknown key or value) and
// keeps the others.
void to_json(nlohmann::json& j, const Readings& r);
void from_json(const nlohmann::json& j, Readings& r);

// The options that decide a run's numbers, as JSON: out_dir, data_dir, the
// seeds, budgets, learning rates, lambda, the readings and extras (not jobs,
// the cache, resume or callbacks, which change where and how fast, not what).
void to_json(nlohmann::json& j, const PolicyExperimentOptions& o);
void to_json(nlohmann::json& j, const LavaWorldOptions& o);
void to_json(nlohmann::json& j, const TrainOptions& o);
void to_json(nlohmann::json& j, const TrainRunOptions& o);

// `base` with the keys of `j` over it: keys absent from j keep base's
// values; an unknown key, a wrong type or a bad value is InvalidArgument
// naming the key ("options.iterations: ..."). The result is validated.
PolicyExperimentOptions options_from_json(const nlohmann::json& j, const PolicyExperimentOptions& base);
LavaWorldOptions options_from_json(const nlohmann::json& j, const LavaWorldOptions& base);
TrainOptions options_from_json(const nlohmann::json& j, const TrainOptions& base);
TrainRunOptions options_from_json(const nlohmann::json& j, const TrainRunOptions& base);

// A file a run read: its path as the run opened it and its SHA-256.
struct DataFile {
  std::string path;
  std::string sha256;
};
void to_json(nlohmann::json& j, const DataFile& f);
// The files with their digests (InputError for a file that cannot be read).
std::vector<DataFile> data_files(const std::vector<std::string>& paths);

// The JSON object of config.json: {"format", "psd": {"version",
// "build_fingerprint"}, "command", "options", ...}. `command` names the
// run ("reproduce pointbot"), `options` is to_json of its options; the
// caller adds the run's own keys (seeds, data, learners, cache).
nlohmann::json run_config(const std::string& command, const nlohmann::json& options);

// The config.json of a psd train run: its options, the files it read (the
// demonstrations' pair and the initial policy) with their SHA-256.
nlohmann::json train_config(const TrainRunOptions& options, const std::vector<std::string>& files);

// config.json read back: InputError naming the file for one that is not
// JSON, not an object of kConfigFormat, or has no "command" and "options".
nlohmann::json read_run_config(const std::string& path);

}  // namespace psd::experiments
