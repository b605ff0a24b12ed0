// psd reproduce <experiment> and psd generate <data set>.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "progress.hpp"
#include "psd/experiments/lava_world.hpp"
#include "psd/experiments/lava_world_data.hpp"
#include "psd/experiments/pointbot.hpp"
#include "psd/experiments/pointbot_data.hpp"

#ifndef PSD_SOURCE_DATA_DIR
#define PSD_SOURCE_DATA_DIR ""
#endif

namespace psd::cli {

namespace {

// data/<name> next to the installed binary (../share/psd/data), in the source
// tree of this build, or empty when neither exists (the caller regenerates)
std::string find_data_dir(const std::string& name) {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::vector<std::filesystem::path> places;
  if (!ec) {
    places.push_back(exe.parent_path() / ".." / "share" / "psd" / "data" / name);
    places.push_back(exe.parent_path() / ".." / ".." / "data" / name);
  }
  if (std::string(PSD_SOURCE_DATA_DIR).size()) places.push_back(std::filesystem::path(PSD_SOURCE_DATA_DIR) / name);
  for (const auto& p : places)
    if (std::filesystem::exists(p / "demos.csv", ec)) return std::filesystem::weakly_canonical(p, ec).string();
  return "";
}

}  // namespace

Runner add_reproduce(CLI::App& app) {
  struct Args {
    std::string experiment, out, data;
    std::uint64_t seed = 0;
    bool quick = false;
    int jobs = 0, splits = 100, weights = 1000;
    double broil_lambda = 0.5, broil_alpha = 0.95;
    int iterations = 2000, alpha_iterations = 4000, eval_rollouts = 1000;
    double learning_rate = 3e-4;
    bool resume = false;
  };
  auto args = std::make_shared<Args>();
  app.add_option("experiment", args->experiment,
                 "Experiment to run: lava-world (Table 1, Figures 4-6) or pointbot (Table 2's Point Bot rows, Figures 8, 12)")
      ->required()
      ->check(CLI::IsMember({"lava-world", "pointbot"}));
  app.add_option("--out", args->out, "Output folder (default results/<experiment> in the working directory)");
  app.add_option("--data", args->data, "Folder with the experiment's data (default: the shipped data/, else regenerated)");
  app.add_option("--seed", args->seed, "Seed of splits, random reward weights and MCMC chains")->capture_default_str();
  app.add_flag("--quick", args->quick, "Reduced budget that finishes in seconds (3 splits, 200 weights)");
  app.add_option("--jobs", args->jobs, "Worker threads (0: all cores); results do not depend on it")->capture_default_str();
  app.add_option("--splits", args->splits, "lava-world: random 12 + 12 train/test splits")->capture_default_str();
  app.add_option("--weights", args->weights, "Random simplex reward weights for the dominance rate")->capture_default_str();
  app.add_option("--broil-lambda", args->broil_lambda, "lava-world: BROIL's weight of the expected return in [0, 1]")->capture_default_str();
  app.add_option("--broil-alpha", args->broil_alpha, "lava-world: BROIL's CVaR level in [0, 1)")->capture_default_str();
  app.add_option("--iterations", args->iterations, "pointbot: PSD iterations of Algorithm 1")->capture_default_str();
  app.add_option("--alpha-iterations", args->alpha_iterations, "pointbot: PSD-alpha* iterations")->capture_default_str();
  app.add_option("--learning-rate", args->learning_rate, "pointbot: Adam learning rate of the policy")->capture_default_str();
  app.add_option("--eval-rollouts", args->eval_rollouts, "pointbot: rollouts per policy for the evaluation")->capture_default_str();
  app.add_flag("--resume", args->resume, "pointbot: continue from the checkpoints in <out>/checkpoints");
  return [args]() {
    if (args->experiment == "pointbot") {
      experiments::PointBotOptions o;
      o.out_dir = args->out.empty() ? "results/pointbot" : args->out;
      o.data_dir = args->data.empty() ? find_data_dir("pointbot") : args->data;
      if (!args->data.empty() && !std::filesystem::exists(args->data + "/demos.csv"))
        throw UsageError("--data: " + args->data + "/demos.csv does not exist");
      if (args->iterations < 1 || args->alpha_iterations < 1 || args->eval_rollouts < 1 || args->weights < 1)
        throw UsageError("--iterations, --alpha-iterations, --eval-rollouts and --weights must be >= 1");
      if (!(args->learning_rate > 0)) throw UsageError("--learning-rate must be > 0");
      if (args->jobs < 0) throw UsageError("--jobs must be >= 0");
      o.seed = args->seed;
      o.quick = args->quick;
      o.jobs = args->jobs;
      o.iterations = args->iterations;
      o.alpha_iterations = args->alpha_iterations;
      o.learning_rate = args->learning_rate;
      o.eval_rollouts = args->eval_rollouts;
      o.num_weights = args->weights;
      o.resume = args->resume;
      std::cerr << "pointbot: data " << (o.data_dir.empty() ? "regenerated in memory" : o.data_dir) << ", output "
                << o.out_dir << "\n";
      ProgressLine progress("pointbot");
      o.on_progress = [&progress](const std::string& learner, int it, int total, double objective, double best,
                                  double pareto_min) {
        progress.update(it, total,
                        fmt::format("{}  objective {:.4f}  best {:.4f}  Pareto min {:.2f}", learner, objective, best, pareto_min));
      };
      const auto rep = experiments::run_pointbot(o);
      progress.finish();
      std::cout << rep.summary << "\nwrote:";
      for (const auto& f : rep.files) std::cout << " " << f;
      std::cout << "\n";
      return 0;
    }
    experiments::LavaWorldOptions o;
    o.out_dir = args->out.empty() ? "results/lava_world" : args->out;
    o.data_dir = args->data.empty() ? find_data_dir("lava_world") : args->data;
    if (!args->data.empty() && !std::filesystem::exists(args->data + "/demos.csv"))
      throw UsageError("--data: " + args->data + "/demos.csv does not exist");
    if (args->splits < 1) throw UsageError("--splits must be >= 1");
    if (args->weights < 1) throw UsageError("--weights must be >= 1");
    if (args->jobs < 0) throw UsageError("--jobs must be >= 0");
    if (!(args->broil_lambda >= 0 && args->broil_lambda <= 1)) throw UsageError("--broil-lambda must be in [0, 1]");
    if (!(args->broil_alpha >= 0 && args->broil_alpha < 1)) throw UsageError("--broil-alpha must be in [0, 1)");
    o.seed = args->seed;
    o.quick = args->quick;
    o.jobs = args->jobs;
    o.splits = args->splits;
    o.num_weights = args->weights;
    o.broil_lambda = args->broil_lambda;
    o.broil_alpha = args->broil_alpha;
    std::cerr << "lava-world: data " << (o.data_dir.empty() ? "regenerated in memory" : o.data_dir) << ", output "
              << o.out_dir << "\n";
    ProgressLine progress("lava-world splits");
    o.on_progress = [&progress](int done, int total) { progress.update(done, total); };
    const auto rep = experiments::run_lava_world(o);
    progress.finish();
    std::cout << rep.summary;
    std::cout << "\nwrote:";
    for (const auto& f : rep.files) std::cout << " " << f;
    std::cout << "\n";
    return 0;
  };
}

Runner add_generate(CLI::App& app) {
  struct Args {
    std::string data_set, out;
    std::uint64_t seed = 7;
  };
  auto args = std::make_shared<Args>();
  app.add_option("data_set", args->data_set,
                 "Data set to regenerate: lava-world (candidates.csv, demos.csv) or pointbot (demos*.csv)")
      ->required()
      ->check(CLI::IsMember({"lava-world", "pointbot"}));
  app.add_option("--out", args->out, "Output folder (default data/<data set>)");
  app.add_option("--seed", args->seed, "pointbot: seed of the scripted demonstrator")->capture_default_str();
  return [args]() {
    if (args->data_set == "pointbot") {
      const std::string dir = args->out.empty() ? "data/pointbot" : args->out;
      const env::PointBot bot;
      experiments::write_pointbot_demos(experiments::make_pointbot_demos(bot, args->seed, false), bot, dir, "demos");
      experiments::write_pointbot_demos(experiments::make_pointbot_demos(bot, args->seed, true), bot, dir, "demos_noisy");
      std::cout << "wrote " << dir << "/demos.csv, demos_steps.csv, demos_noisy.csv, demos_noisy_steps.csv\n";
      return 0;
    }
    const std::string dir = args->out.empty() ? "data/lava_world" : args->out;
    const auto data = experiments::make_lava_world_data(env::lava_world());
    experiments::write_lava_world_data(data, dir);
    std::cout << fmt::format("wrote {}/candidates.csv ({} candidates) and {}/demos.csv ({} demonstrations)\n", dir,
                             data.candidates.size(), dir, data.demos.size());
    return 0;
  };
}

}  // namespace psd::cli
