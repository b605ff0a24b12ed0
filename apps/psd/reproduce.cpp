// psd reproduce <experiment> and psd generate <data set>.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "progress.hpp"
#include "psd/experiments/lava_world.hpp"
#include "psd/experiments/lava_world_data.hpp"
#include "psd/experiments/pointbot.hpp"
#include "psd/experiments/pointbot_data.hpp"
#include "psd/io/csv.hpp"
#ifdef PSD_WITH_REACHER
#include "psd/experiments/reacher.hpp"
#include "psd/experiments/reacher_data.hpp"
#endif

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

// Copies the options shared by the policy-model experiments (pointbot,
// reacher) into their options struct; zero means "the experiment's default".
template <class Args, class Options>
void apply_policy_args(const Args& a, Options& o) {
  if (a.iterations < 0 || a.alpha_iterations < 0 || a.gail_iterations < 0 || a.eval_rollouts < 1 || a.weights < 1)
    throw UsageError("--iterations, --alpha-iterations and --gail-iterations must be >= 1, --eval-rollouts and --weights >= 1");
  if (a.learning_rate < 0) throw UsageError("--learning-rate must be > 0");
  if (a.jobs < 0) throw UsageError("--jobs must be >= 0");
  o.seed = a.seed;
  o.quick = a.quick;
  o.jobs = a.jobs;
  if (a.iterations) o.iterations = a.iterations;
  if (a.alpha_iterations) o.alpha_iterations = a.alpha_iterations;
  if (a.gail_iterations) o.gail_iterations = a.gail_iterations;
  if (a.learning_rate) o.learning_rate = a.learning_rate;
  o.eval_rollouts = a.eval_rollouts;
  o.num_weights = a.weights;
  o.resume = a.resume;
}

// The progress callback of the policy-model experiments, on one line.
auto policy_progress(ProgressLine& progress) {
  return [&progress](const std::string& learner, int it, int total, const std::string& detail) {
    progress.update(it, total, learner + "  " + detail);
  };
}

void print_report(const std::string& summary, const std::vector<std::string>& files) {
  std::cout << summary << "\nwrote:";
  for (const auto& f : files) std::cout << " " << f;
  std::cout << "\n";
}

}  // namespace

Runner add_reproduce(CLI::App& app) {
  struct Args {
    std::string experiment, out, data;
    std::uint64_t seed = 0;
    bool quick = false;
    int jobs = 0, splits = 100, weights = 1000;
    double broil_lambda = 0.5, broil_alpha = 0.95;
    int iterations = 0, alpha_iterations = 0, gail_iterations = 0, eval_rollouts = 1000;  // 0: the experiment's default
    double learning_rate = 0;
    double lambda = 0;
    bool resume = false;
  };
  auto args = std::make_shared<Args>();
  app.add_option("experiment", args->experiment,
                 "Experiment to run: lava-world (Table 1, Figures 4-6), pointbot (Table 2's Point Bot rows, Figures 8, 11, 12) "
                 "or reacher (Table 2's Reacher rows and Figure 8's Reacher panels)")
      ->required()
      ->check(CLI::IsMember({"lava-world", "pointbot", "reacher"}));
  app.add_option("--out", args->out, "Output folder (default results/<experiment> in the working directory)");
  app.add_option("--data", args->data, "Folder with the experiment's data (default: the shipped data/, else regenerated)");
  app.add_option("--seed", args->seed, "Seed of splits, random reward weights and MCMC chains")->capture_default_str();
  app.add_flag("--quick", args->quick, "Reduced budget that finishes in seconds (3 splits, 200 weights)");
  app.add_option("--jobs", args->jobs, "Worker threads (0: all cores); results do not depend on it")->capture_default_str();
  app.add_option("--splits", args->splits, "lava-world: random 12 + 12 train/test splits")->capture_default_str();
  app.add_option("--weights", args->weights, "Random simplex reward weights for the dominance rate")->capture_default_str();
  app.add_option("--broil-lambda", args->broil_lambda, "lava-world: BROIL's weight of the expected return in [0, 1]")->capture_default_str();
  app.add_option("--broil-alpha", args->broil_alpha, "lava-world: BROIL's CVaR level in [0, 1)")->capture_default_str();
  app.add_option("--iterations", args->iterations, "pointbot, reacher: PSD iterations of Algorithm 1 (default 2000 / 400)");
  app.add_option("--alpha-iterations", args->alpha_iterations, "pointbot, reacher: PSD-alpha* iterations (default 4000 / 1000)");
  app.add_option("--gail-iterations", args->gail_iterations,
                 "pointbot, reacher: iterations of GAIL, RAIL and each InfoGAIL* mode (default 1000 / 300)");
  app.add_option("--learning-rate", args->learning_rate, "pointbot, reacher: Adam learning rate of the policy (default 3e-4 / 3e-3)");
  app.add_option("--eval-rollouts", args->eval_rollouts, "pointbot, reacher: rollouts per policy for the evaluation")->capture_default_str();
  app.add_flag("--resume", args->resume, "pointbot, reacher: continue from the checkpoints in <out>/checkpoints");
  app.add_option("--lambda", args->lambda, "reacher: quadratic regularisation of the matching (default 0.01; the paper: 1000)");
  return [args]() {
    if (args->experiment == "pointbot") {
      experiments::PointBotOptions o;
      o.out_dir = args->out.empty() ? "results/pointbot" : args->out;
      o.data_dir = args->data.empty() ? find_data_dir("pointbot") : args->data;
      if (!args->data.empty() && !std::filesystem::exists(args->data + "/demos.csv"))
        throw UsageError("--data: " + args->data + "/demos.csv does not exist");
      apply_policy_args(*args, o);
      std::cerr << "pointbot: data " << (o.data_dir.empty() ? "regenerated in memory" : o.data_dir) << ", output "
                << o.out_dir << "\n";
      ProgressLine progress("pointbot");
      o.on_progress = policy_progress(progress);
      const auto rep = experiments::run_pointbot(o);
      progress.finish();
      print_report(rep.summary, rep.files);
      return 0;
    }
    if (args->experiment == "reacher") {
#ifdef PSD_WITH_REACHER
      experiments::ReacherOptions o;
      o.out_dir = args->out.empty() ? "results/reacher" : args->out;
      o.data_dir = args->data.empty() ? find_data_dir("reacher") : args->data;
      if (o.data_dir.empty() || !std::filesystem::exists(o.data_dir + "/demos.csv"))
        throw UsageError("reacher: no demonstrations found (data/reacher/demos.csv); run psd generate reacher or pass --data");
      apply_policy_args(*args, o);
      if (args->lambda < 0) throw UsageError("--lambda must be > 0");
      if (args->lambda) o.lambda = args->lambda;
      std::cerr << "reacher: data " << o.data_dir << ", output " << o.out_dir << "\n";
      ProgressLine progress("reacher");
      o.on_progress = policy_progress(progress);
      const auto rep = experiments::run_reacher(o);
      progress.finish();
      print_report(rep.summary, rep.files);
      return 0;
#else
      throw UsageError("reacher: this psd was built without MuJoCo or libtorch (install libmujoco-dev and libtorch-dev)");
#endif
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
    int expert_steps = 20000;
    bool reuse_experts = false;
  };
  auto args = std::make_shared<Args>();
  app.add_option("data_set", args->data_set,
                 "Data set to regenerate: lava-world (candidates.csv, demos.csv) or pointbot (demos*.csv)")
      ->required()
      ->check(CLI::IsMember({"lava-world", "pointbot", "reacher"}));
  app.add_option("--out", args->out, "Output folder (default data/<data set>)");
  app.add_option("--seed", args->seed, "pointbot, reacher: seed of the demonstrator (and of the SAC experts)")->capture_default_str();
  app.add_option("--expert-steps", args->expert_steps, "reacher: SAC environment steps per expert")->capture_default_str();
  app.add_flag("--reuse-experts", args->reuse_experts, "reacher: keep the experts already in the folder, regenerate only the demonstrations");
  return [args]() {
    if (args->data_set == "reacher") {
#ifdef PSD_WITH_REACHER
      const std::string dir = args->out.empty() ? "data/reacher" : args->out;
      std::filesystem::create_directories(dir);
      const env::Reacher env;
      const int h = experiments::kReacherExpertHidden;
      std::vector<learn::SacActor> experts;
      std::string report = "target,episode,final_distance\n";
      for (int target = 0; target < 2; ++target) {
        const std::string path = dir + (target == 0 ? "/expert_red.pt" : "/expert_yellow.pt");
        if (args->reuse_experts) {
          experts.push_back(learn::SacActor::load(path, env.observation_size(), env.action_size(), h));
        } else {
          ProgressLine progress(std::string("SAC expert ") + (target == 0 ? "red" : "yellow"));
          auto r = experiments::train_reacher_expert(env, target, args->seed + static_cast<std::uint64_t>(target),
                                                     args->expert_steps, [&](const learn::SacProgress& p) {
            progress.update(p.step, args->expert_steps, fmt::format("return {:.2f}  alpha {:.3f}", p.last_return, p.alpha));
          });
          progress.finish();
          r.actor.save(path);
          experts.push_back(std::move(r.actor));
        }
        const auto d = experiments::expert_final_distances(env, experts.back(), target, 100, 99);
        for (std::size_t e = 0; e < d.size(); ++e) report += fmt::format("{},{},{:.6f}\n", target == 0 ? "red" : "yellow", e, d[e]);
        std::vector<double> sorted = d;
        std::sort(sorted.begin(), sorted.end());
        std::cout << fmt::format("expert {}: final distance median {:.4f}, 90% {:.4f}, max {:.4f} (100 episodes)\n",
                                 target == 0 ? "red" : "yellow", sorted[50], sorted[90], sorted.back());
      }
      io::write_file_atomic(dir + "/expert_final_distances.csv", report);
      experiments::write_reacher_demos(experiments::make_reacher_demos(env, experts[0], experts[1], args->seed), env, dir);
      std::cout << "wrote " << dir << "/expert_red.pt, expert_yellow.pt, expert_final_distances.csv, demos.csv, demos_steps.csv\n";
      return 0;
#else
      throw UsageError("reacher: this psd was built without MuJoCo or libtorch");
#endif
    }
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
