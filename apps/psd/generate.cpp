// psd generate <data set>: the shipped data sets regenerated (Lava World's
// candidates and demonstrations, Point Bot's demonstrator, the Reacher's SAC
// experts and demonstrations, with their calibration grids).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "progress.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/env/point_bot.hpp"
#include "psd/env/reacher.hpp"
#include "psd/experiments/lava_world_data.hpp"
#include "psd/experiments/pointbot.hpp"
#include "psd/experiments/pointbot_data.hpp"
#include "psd/experiments/registry.hpp"

namespace psd::cli {

Runner add_generate(CLI::App& app) {
  struct Args {
    std::string data_set, episode = "goal";
    experiments::GenerateOptions o;
  };
  auto args = std::make_shared<Args>();
  experiments::GenerateOptions& o = args->o;
  app.add_option("data_set", args->data_set,
                 "Data set to regenerate: lava-world (candidates.csv, demos.csv), pointbot (demos*.csv) or reacher "
                 "(SAC experts expert_*.json, demos*.csv)")
      ->required()
      ->check(CLI::IsMember({"lava-world", env::kPointBotName, env::kReacherName}));
  app.add_option("--out", o.out, "Output folder (default data/<data set>)");
  app.add_option("--seed", o.seed, "pointbot, reacher: seed of the demonstrator (and of the SAC experts)")->capture_default_str();
  app.add_option("--expert-steps", o.expert_steps, "reacher: SAC environment steps per expert")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--reuse-experts", o.reuse_experts, "reacher: keep the experts already in the folder, regenerate only the demonstrations");
  app.add_option("--checkpoint-every", o.checkpoint_every,
                 "reacher: SAC steps between checkpoints in <out>/checkpoints (at the next episode end; 0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--resume", o.resume, "reacher: continue each expert from its checkpoint in <out>/checkpoints (the same expert, byte for byte)");
  app.add_option("--experts", o.experts_dir, "reacher, with --reuse-experts: the folder to read the experts from (default: --out)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--episode", args->episode, "pointbot: goal (episodes end at the goal) or fixed-horizon (docs/readings.md)")
      ->check(CLI::IsMember({"goal", "fixed-horizon"}))
      ->capture_default_str();
  app.add_option("--p-max", o.p_max, "reacher: expert probability of the first demonstration of a target")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option("--p-min", o.p_min, "reacher: expert probability of the last demonstration of a target")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option_function<std::string>(
         "--mixing", [args](const std::string& v) { args->o.per_step = v == "per-step"; },
         "reacher: expert or random per step or per demonstration")
      ->check(CLI::IsMember({"per-step", "per-trajectory"}))
      ->default_str(o.per_step ? "per-step" : "per-trajectory");
  app.add_option_function<std::string>(
         "--expert-action", [args](const std::string& v) { args->o.sampled_expert = v == "sampled"; },
         "reacher: the expert's action, a sample of its Gaussian or its mean (tanh of the mean)")
      ->check(CLI::IsMember({"sampled", "mean"}))
      ->default_str(o.sampled_expert ? "sampled" : "mean");
  app.add_option("--layout", o.layout,
                 "reacher: the targets at +-ANGLE degrees from the arm's start direction, radius 0.15 (docs/data.md's "
                 "layouts; default: the same-side layout)")
      ->check(CLI::Range(1.0, 179.0));
  app.add_flag("--calibrate", o.calibrate,
               "reacher: also write calibration.csv, the demonstration statistics of the generator's grid (docs/reacher.md); "
               "pointbot: also calibration.csv and calibrated/, the demonstrator nearest the paper's Demonstrations row "
               "(docs/readings.md, demos=calibrated)");
  app.add_flag("--paper-like", o.paper_like,
               "pointbot: also paper_like/, the click demonstrator calibrated by docs/data.md's rule, with calibration.csv "
               "and replication.csv; reacher (with --layout): instead of the scheduled set, paper_like/ with its experts, "
               "docs/data.md's layout check and grid (calibration.csv), replication.csv and the rule's demonstrations");
  return [args]() {
    experiments::GenerateOptions options = args->o;
    if (args->data_set == "lava-world") {
      const std::string dir = options.out.empty() ? "data/lava_world" : options.out;
      const auto data = experiments::make_lava_world_data(env::lava_world());
      experiments::write_lava_world_data(data, dir);
      std::cout << fmt::format("wrote {}/candidates.csv ({} candidates) and {}/demos.csv ({} demonstrations)\n", dir,
                               data.candidates.size(), dir, data.demos.size());
      return 0;
    }
    options.end_at_goal = args->episode == "goal";
    std::map<std::string, std::unique_ptr<ProgressLine>> lines;
    options.on_progress = [&lines](const std::string& what, long done, long total, const std::string& detail) {
      auto& line = lines[what];
      if (!line) line = std::make_unique<ProgressLine>(what);
      line->update(done, total, detail);
      if (done >= total) line->finish();
    };
    const experiments::GenerateReport r = experiments::generate_environment_data(args->data_set, options);
    for (const std::string& m : r.messages) std::cout << m << "\n";
    return 0;
  };
}

}  // namespace psd::cli
