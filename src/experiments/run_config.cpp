// config.json: what a run resolved, written beside its outputs and read back to rerun it.
#include "psd/experiments/run_config.hpp"

#include <fmt/format.h>

#include "psd/algo/options_json.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/core/sha256.hpp"
#include "psd/core/version.hpp"

namespace psd::experiments {

void to_json(nlohmann::json& j, const Readings& r) {
  j = nlohmann::json::object();
  for (const ReadingSwitch& s : reading_catalogue()) j[s.key] = r.get(s.key);
}

void from_json(const nlohmann::json& j, Readings& r) {
  if (!j.is_object()) throw InvalidArgument("readings: expected an object of \"key\": \"value\"");
  for (const auto& [key, value] : j.items()) {
    if (!value.is_string()) throw InvalidArgument("readings." + key + ": expected a string");
    r.set(key + "=" + value.get<std::string>());
  }
}

void to_json(nlohmann::json& j, const PolicyExperimentOptions& o) {
  j = {{"out_dir", o.out_dir},
       {"data_dir", o.data_dir},
       {"seed", o.seed},
       {"seeds", o.seeds},
       {"quick", o.quick},
       {"iterations", o.iterations},
       {"alpha_iterations", o.alpha_iterations},
       {"gail_iterations", o.gail_iterations},
       {"learning_rate", o.learning_rate},
       {"alpha_learning_rate", o.alpha_learning_rate},
       {"lambda", o.lambda},
       {"readings", o.readings},
       {"extras", o.extras},
       {"rollouts", o.rollouts},
       {"eval_rollouts", o.eval_rollouts},
       {"num_weights", o.num_weights}};
}

void to_json(nlohmann::json& j, const LavaWorldOptions& o) {
  j = {{"out_dir", o.out_dir}, {"data_dir", o.data_dir}, {"splits", o.splits}, {"num_weights", o.num_weights},
       {"seed", o.seed},       {"quick", o.quick},       {"broil_lambda", o.broil_lambda}, {"broil_alpha", o.broil_alpha}};
}

void to_json(nlohmann::json& j, const TrainOptions& o) {
  j = {{"trainer", o.trainer},         {"bc_iterations", o.bc_iterations}, {"hidden", o.hidden},
       {"initial_std", o.initial_std}, {"policy_std", o.policy_std}};
}

void to_json(nlohmann::json& j, const TrainRunOptions& o) {
  j = {{"env", o.env}, {"env_options", o.env_options}, {"demos", o.demos}, {"init", o.init}, {"train", o.train}};
}

namespace {

// base's JSON with j's keys over it, every key of j known to base's form;
// nested objects (trainer) merged key by key, readings and env_options taken whole
nlohmann::json merged(const nlohmann::json& base, const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw InvalidArgument(where + ": expected a JSON object");
  nlohmann::json out = base;
  for (const auto& [key, value] : j.items()) {
    if (!base.contains(key)) throw InvalidArgument(fmt::format("{}.{}: not an option of this run", where, key));
    const nlohmann::json& b = base.at(key);
    if (b.is_object()) {
      // readings and an environment's keyword options are taken whole (their own code checks the keys)
      out[key] = key == "readings" || key == "env_options" ? value : merged(b, value, where + "." + key);
      continue;
    }
    // the type of the default: a number for a number, a string for a string, ...
    const bool number_ok = b.is_number() && value.is_number() && (b.is_number_float() || value.is_number_integer());
    if (!number_ok && b.type() != value.type() && !(b.is_array() && value.is_array()))
      throw InvalidArgument(fmt::format("{}.{}: expected {} like {}, got {}", where, key, b.type_name(), b.dump(), value.dump()));
    out[key] = value;
  }
  return out;
}

// nlohmann's and the options' own errors as InvalidArgument naming the place
template <class Get>
auto converted(const std::string& where, const Get& get) {
  try {
    return get();
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(where + ": " + e.what());
  }
}

}  // namespace

PolicyExperimentOptions options_from_json(const nlohmann::json& j, const PolicyExperimentOptions& base) {
  const nlohmann::json m = merged(nlohmann::json(base), j, "options");
  PolicyExperimentOptions o = base;
  converted("options", [&] {
    o.out_dir = m.at("out_dir").get<std::string>();
    o.data_dir = m.at("data_dir").get<std::string>();
    o.seed = m.at("seed").get<std::uint64_t>();
    o.seeds = m.at("seeds").get<int>();
    o.quick = m.at("quick").get<bool>();
    o.iterations = m.at("iterations").get<int>();
    o.alpha_iterations = m.at("alpha_iterations").get<int>();
    o.gail_iterations = m.at("gail_iterations").get<int>();
    o.learning_rate = m.at("learning_rate").get<double>();
    o.alpha_learning_rate = m.at("alpha_learning_rate").get<double>();
    o.lambda = m.at("lambda").get<double>();
    o.extras = m.at("extras").get<bool>();
    o.rollouts = m.at("rollouts").get<int>();
    o.eval_rollouts = m.at("eval_rollouts").get<int>();
    o.num_weights = m.at("num_weights").get<int>();
    return 0;
  });
  if (j.contains("readings")) {
    o.readings = base.readings;
    from_json(j.at("readings"), o.readings);
  }
  o.validate();
  return o;
}

LavaWorldOptions options_from_json(const nlohmann::json& j, const LavaWorldOptions& base) {
  const nlohmann::json m = merged(nlohmann::json(base), j, "options");
  LavaWorldOptions o = base;
  converted("options", [&] {
    o.out_dir = m.at("out_dir").get<std::string>();
    o.data_dir = m.at("data_dir").get<std::string>();
    o.splits = m.at("splits").get<int>();
    o.num_weights = m.at("num_weights").get<int>();
    o.seed = m.at("seed").get<std::uint64_t>();
    o.quick = m.at("quick").get<bool>();
    o.broil_lambda = m.at("broil_lambda").get<double>();
    o.broil_alpha = m.at("broil_alpha").get<double>();
    return 0;
  });
  o.validate();
  return o;
}

TrainOptions options_from_json(const nlohmann::json& j, const TrainOptions& base) {
  const nlohmann::json m = merged(nlohmann::json(base), j, "options");
  TrainOptions o = base;
  converted("options", [&] {
    const algo::PsdTrainerOptions t = m.at("trainer").get<algo::PsdTrainerOptions>();
    // the fields the JSON form has; the run-local ones (checkpoints, communicator) stay base's
    algo::PsdTrainerOptions& r = o.trainer;
    r.iterations = t.iterations;
    r.rollouts = t.rollouts;
    r.learning_rate = t.learning_rate;
    r.margin = t.margin;
    r.lambda = t.lambda;
    r.signal = t.signal;
    r.learn_alpha = t.learn_alpha;
    r.alpha_learning_rate = t.alpha_learning_rate;
    r.alpha_floor = t.alpha_floor;
    r.alpha_update = t.alpha_update;
    r.selection = t.selection;
    r.feature_scale = t.feature_scale;
    r.seed = t.seed;
    r.checkpoint_every = t.checkpoint_every;
    o.bc_iterations = m.at("bc_iterations").get<int>();
    o.hidden = m.at("hidden").get<std::vector<int>>();
    o.initial_std = m.at("initial_std").get<float>();
    o.policy_std = m.at("policy_std").get<algo::PolicyStd>();
    return 0;
  });
  o.validate();
  return o;
}

TrainRunOptions options_from_json(const nlohmann::json& j, const TrainRunOptions& base) {
  const nlohmann::json m = merged(nlohmann::json(base), j, "options");
  TrainRunOptions o = base;
  converted("options", [&] {
    o.env = m.at("env").get<std::string>();
    o.env_options = m.at("env_options");
    o.demos = m.at("demos").get<std::string>();
    o.init = m.at("init").get<std::string>();
    return 0;
  });
  if (j.contains("train")) o.train = options_from_json(j.at("train"), base.train);
  o.validate();
  return o;
}

nlohmann::json train_config(const TrainRunOptions& options, const std::vector<std::string>& files) {
  nlohmann::json c = run_config("train", nlohmann::json(options));
  c["data"] = data_files(files);
  return c;
}

void to_json(nlohmann::json& j, const DataFile& f) { j = {{"path", f.path}, {"sha256", f.sha256}}; }

std::vector<DataFile> data_files(const std::vector<std::string>& paths) {
  std::vector<DataFile> out;
  for (const std::string& p : paths) out.push_back({p, sha256_file(p)});
  return out;
}

nlohmann::json run_config(const std::string& command, const nlohmann::json& options) {
  return {{"format", kConfigFormat},
          {"psd", {{"version", version()}, {"build_fingerprint", build_fingerprint()}}},
          {"command", command},
          {"options", options}};
}

nlohmann::json read_run_config(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, 0, 0, std::string("not JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kConfigFormat)
    throw InputError(path, 0, 0, std::string("not a psd run config (expected \"format\": \"") + kConfigFormat + "\")");
  if (!j.contains("command") || !j["command"].is_string() || !j.contains("options") || !j["options"].is_object())
    throw InputError(path, 0, 0, "a run config needs \"command\" (a string) and \"options\" (an object)");
  return j;
}

}  // namespace psd::experiments
