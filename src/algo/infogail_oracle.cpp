// InfoGAIL* (the paper's oracle InfoGAIL): per-mode GAIL and their mixture.

#include "psd/algo/infogail_oracle.hpp"

#include "common/model_json.hpp"

#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/core/parallel.hpp"

namespace psd::algo {

void ModeMixture::validate() const {
  if (modes.empty() || policies.size() != modes.size() || weights.size() != modes.size())
    throw InvalidArgument("ModeMixture: need one policy and one weight per mode");
  double total = 0;
  for (double w : weights) {
    if (!(w >= 0)) throw InvalidArgument("ModeMixture: weights must be >= 0");
    total += w;
  }
  if (std::abs(total - 1) > 1e-9) throw InvalidArgument("ModeMixture: weights must sum to 1");
  for (const auto& p : policies)
    if (p.observation_size() != policies[0].observation_size() || p.action_size() != policies[0].action_size())
      throw InvalidArgument("ModeMixture: the policies have different sizes");
}

std::string ModeMixture::to_json() const {
  nlohmann::json j;
  j["format"] = "psd-mode-mixture-1";
  j["modes"] = modes;
  j["weights"] = weights;
  j["policies"] = nlohmann::json::array();
  for (const auto& p : policies) j["policies"].push_back(nlohmann::json::parse(p.to_json()));
  return j.dump();
}

ModeMixture ModeMixture::from_json(const std::string& text) {
  const nlohmann::json j = parse_model_json(text, "mixture file", "psd-mode-mixture-1");
  ModeMixture m;
  try {
    m.modes = j.at("modes").get<std::vector<std::string>>();
    m.weights = j.at("weights").get<std::vector<double>>();
    for (const auto& p : j.at("policies")) m.policies.push_back(GaussianMlp::from_json(p.dump()));
    m.validate();
  } catch (const std::exception& e) {
    throw InvalidArgument(std::string("mixture file: ") + e.what());
  }
  return m;
}

std::vector<int> sample_modes(const std::vector<double>& weights, int count, std::uint64_t seed) {
  if (weights.empty() || count < 0) throw InvalidArgument("sample_modes: need weights and count >= 0");
  std::vector<int> modes(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    Rng rng = Rng::child(seed, static_cast<std::uint64_t>(i));
    double u = rng.uniform();
    int m = 0;
    while (m + 1 < static_cast<int>(weights.size()) && u >= weights[static_cast<std::size_t>(m)]) u -= weights[static_cast<std::size_t>(m++)];
    modes[static_cast<std::size_t>(i)] = m;
  }
  return modes;
}

std::vector<env::Trajectory> collect_mixture_rollouts(const env::Environment& env, const ModeMixture& mixture,
                                                 const RolloutBatchOptions& options, std::vector<int>* modes_out) {
  mixture.validate();
  if (options.count < 1) throw InvalidArgument("collect_mixture_rollouts: count must be >= 1");
  // the modes draw from a stream of their own, apart from the episodes'
  const std::vector<int> modes = sample_modes(mixture.weights, options.count, Rng::child(options.seed, 0x40DE).next_u64());
  std::vector<env::Trajectory> out(static_cast<std::size_t>(options.count));
  for (std::size_t m = 0; m < mixture.policies.size(); ++m) {
    RolloutBatchOptions ro = options;
    ro.episodes.clear();
    for (int i = 0; i < options.count; ++i)
      if (modes[static_cast<std::size_t>(i)] == static_cast<int>(m)) ro.episodes.push_back(static_cast<std::uint64_t>(i));
    if (ro.episodes.empty()) continue;
    std::vector<env::Trajectory> part = collect_rollouts(env, mixture.policies[m], ro);
    for (std::size_t k = 0; k < part.size(); ++k) out[ro.episodes[k]] = std::move(part[k]);
  }
  if (modes_out) *modes_out = modes;
  return out;
}

ModeSplit split_by_mode(const std::vector<env::Trajectory>& demos, const std::vector<std::string>& labels) {
  if (demos.empty()) throw InvalidArgument("split_by_mode: no demonstrations");
  if (labels.size() != demos.size()) throw InvalidArgument("split_by_mode: need one label per demonstration");
  ModeSplit split;
  for (std::size_t i = 0; i < demos.size(); ++i) {
    if (labels[i].empty()) throw InvalidArgument("split_by_mode: demonstration " + std::to_string(i) + " has no label");
    auto it = std::find(split.modes.begin(), split.modes.end(), labels[i]);
    if (it == split.modes.end()) {
      split.modes.push_back(labels[i]);
      split.demos.emplace_back();
      it = split.modes.end() - 1;
    }
    split.demos[static_cast<std::size_t>(it - split.modes.begin())].push_back(demos[i]);
  }
  for (const auto& d : split.demos) split.weights.push_back(static_cast<double>(d.size()) / static_cast<double>(demos.size()));
  return split;
}

void OracleInfoGailOptions::validate() const {
  if (jobs < 1) throw InvalidArgument("OracleInfoGailOptions: jobs must be >= 1");
  bc.validate();
  gail.validate();
}

OracleInfoGailResult train_infogail_oracle(const env::Environment& env, const std::vector<env::Trajectory>& demos,
                                           const std::vector<std::string>& labels, const OracleInfoGailOptions& options,
                                           const std::function<void(int, const GailIterationLog&)>& on_iteration) {
  options.validate();
  if (options.initial && (options.initial->observation_size() != env.observation_size() ||
                          options.initial->action_size() != env.action_size()))
    throw InvalidArgument("OracleInfoGailOptions.initial: a policy of another shape than the environment's");
  const ModeSplit split = split_by_mode(demos, labels);
  const std::size_t modes = split.modes.size();
  std::vector<std::optional<GailResult>> trained(modes);
  std::mutex mutex;  // one progress call at a time
  if (!options.checkpoint_dir.empty()) std::filesystem::create_directories(options.checkpoint_dir);
  run_in_parallel(modes, options.jobs, [&](std::size_t m) {
    BehaviorCloningOptions bc = options.bc;
    bc.seed = Rng::child(options.seed, 2 * m).next_u64();
    const GaussianMlp init = options.initial ? *options.initial
                                             : behavior_cloning(split.demos[m], env.observation_size(), env.action_size(), bc).policy;
    GailOptions g = options.gail;
    g.seed = Rng::child(options.seed, 2 * m + 1).next_u64();
    if (!options.checkpoint_dir.empty()) {
      g.checkpoint_path = options.checkpoint_dir + "/infogail_" + safe_file_stem(split.modes[m]) + ".json";
      if (options.resume && std::filesystem::exists(g.checkpoint_path)) g.resume_from = g.checkpoint_path;
    }
    trained[m] = train_gail(env, split.demos[m], init, g, [&](const GailIterationLog& l) {
      if (!on_iteration) return;
      std::lock_guard<std::mutex> lock(mutex);
      on_iteration(static_cast<int>(m), l);
    });
  });
  OracleInfoGailResult result;
  result.mixture.modes = split.modes;
  result.mixture.weights = split.weights;
  for (auto& t : trained) {
    result.mixture.policies.push_back(t->policy);
    result.runs.push_back(std::move(*t));
  }
  return result;
}

}  // namespace psd::algo
