// psd rollout: sample trajectories of a saved policy on Point Bot or the
// Reacher; writes their features (ready for psd evaluate) and optionally
// their positions.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "psd/env/point_bot.hpp"
#include "psd/algo/common/batched_rollout.hpp"
#include "psd/core/file.hpp"
#include "psd/algo/infogail_oracle.hpp"
#include "psd/core/error.hpp"
#include "psd/io/csv.hpp"

namespace psd::cli {

Runner add_rollout(CLI::App& app) {
  struct Args {
    std::string policy, env = env::kPointBotName, out, states;
    int n = 1000;
    std::uint64_t seed = 0;
    bool deterministic = false;
    nlohmann::json env_options = nlohmann::json::object();
  };
  auto args = std::make_shared<Args>();
  app.add_option("--policy", args->policy, "Policy file: psd-gaussian-mlp-1 JSON (e.g. results/pointbot/psd.json) or a psd-mode-mixture-1 "
                 "mixture (results/pointbot/infogail.json)")->required();
  app.add_option("--env", args->env, "A registered environment (pointbot; reacher when built with MuJoCo)")
      ->check(kEnvironment)
      ->capture_default_str();
  add_env_option(app, args->env_options);
  app.add_option("-n", args->n, "Number of rollouts")->capture_default_str();
  app.add_option("--seed", args->seed, "Seed of the environments and the action noise")->capture_default_str();
  app.add_flag("--deterministic", args->deterministic, "Act with the policy mean instead of sampling");
  app.add_option("--out", args->out, "Features CSV (one row per rollout)")->required();
  app.add_option("--states", args->states, "Also write the visited states as CSV rows rollout,t,x,y");
  return [args]() {
    if (args->n < 1) throw UsageError("-n must be >= 1");
    std::ifstream in(args->policy);
    if (!in) throw InputError(args->policy, 0, 0, "cannot open policy file");
    std::stringstream text;
    text << in.rdbuf();
    const std::unique_ptr<env::Environment> environment = make_environment(args->env, args->env_options);
    const env::Environment& sim = *environment;
    algo::RolloutBatchOptions o;
    o.count = args->n;
    o.seed = args->seed;
    o.deterministic = args->deterministic;
    o.record_positions = !args->states.empty();
    // a single policy, or a mode mixture (InfoGAIL*'s infogail.json)
    const bool mixture = text.str().find("\"psd-mode-mixture-1\"") != std::string::npos;
    const auto rollouts = [&] {
      try {
        if (mixture) return algo::collect_mixture_rollouts(sim, algo::ModeMixture::from_json(text.str()), o);
        return algo::collect_rollouts(sim, algo::GaussianMlp::from_json(text.str()), o);
      } catch (const InvalidArgument& e) {
        throw InputError(args->policy, 0, 0, e.what());
      }
    }();
    io::write_sample_set_csv(args->out, env::feature_set(sim, rollouts));
    if (!args->states.empty()) {
      std::ostringstream s;
      s << "rollout,t,x,y\n";
      for (std::size_t i = 0; i < rollouts.size(); ++i)
        for (std::size_t k = 0; k + 1 < rollouts[i].positions.size(); k += 2)
          s << i << "," << k / 2 << "," << io::format_double(rollouts[i].positions[k]) << ","
            << io::format_double(rollouts[i].positions[k + 1]) << "\n";
      write_file_atomic(args->states, s.str());
    }
    int terminated = 0;
    for (const auto& r : rollouts) terminated += r.terminated;
    std::cout << fmt::format("{} rollouts of {} on {}: {} ended before the step limit (Point Bot: reached the goal); wrote {}\n",
                             rollouts.size(), args->policy, sim.name(), terminated, args->out);
    return 0;
  };
}

}  // namespace psd::cli
