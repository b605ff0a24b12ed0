// psd reproduce <experiment> and psd generate <data set>.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>

#include "commands.hpp"
#include "progress.hpp"
#include "psd/core/distributed.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/experiments/lava_world.hpp"
#include "psd/experiments/lava_world_data.hpp"
#include "psd/experiments/pointbot.hpp"
#include "psd/experiments/pointbot_data.hpp"
#include "psd/experiments/readings.hpp"
#include "psd/experiments/study.hpp"
#include "psd/io/csv.hpp"
#ifdef PSD_WITH_REACHER
#include "psd/experiments/reacher.hpp"
#include "psd/experiments/reacher_data.hpp"
#endif

namespace psd::cli {

namespace {

void print_report(const std::string& summary, const std::vector<std::string>& files) {
  std::cout << summary << "\nwrote:";
  for (const auto& f : files) std::cout << " " << f;
  std::cout << "\n";
}

// --reading KEY=VALUE: checked by CLI11 against the catalogue (one-line
// message naming the key and its values); the experiment checks that it has
// the switch before any work.
const CLI::Validator kReading(
    [](std::string& text) {
      try {
        experiments::Readings r;
        r.set(text);
        return std::string();
      } catch (const InvalidArgument& e) {
        return std::string(e.what());
      }
    },
    "KEY=VALUE");

void add_reading_option(CLI::App& app, experiments::Readings& readings, experiments::ReadingScope scope) {
  app.add_option_function<std::vector<std::string>>(
         "--reading",
         [&readings](const std::vector<std::string>& values) {
           for (const auto& v : values) readings.set(v);
         },
         "A reading of the paper other than the headline (docs/readings.md); repeatable:\n" + experiments::readings_help(scope))
      ->check(kReading)
      ->take_all();
}

// The options of a policy-model experiment (pointbot, reacher), bound into
// its options struct with CLI11's validators; defaults are the experiment's.
void add_policy_options(CLI::App& app, experiments::PolicyExperimentOptions& o, experiments::ReadingScope scope) {
  add_reading_option(app, o.readings, scope);
  app.add_option("--out", o.out_dir, "Output folder")->capture_default_str();
  app.add_option("--data", o.data_dir, "Folder with the demonstration files (default: the shipped data/)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--seed", o.seed, "Seed of every random choice (named child streams)")->capture_default_str();
  app.add_option("--seeds", o.seeds, "Runs with seeds S, S+1, ...: the table holds their mean and standard deviation")
      ->check(kPositive)->capture_default_str();
  app.add_flag("--quick", o.quick, "Reduced budgets that finish in seconds");
  app.add_option("--jobs", o.jobs, "Learners trained at once (0: all cores); results do not depend on it")
      ->check(kNonNegative)->capture_default_str();
  app.add_option("--iterations", o.iterations, "PSD and subdominance-minimisation iterations of Algorithm 1")
      ->check(kPositive)->capture_default_str();
  app.add_option("--alpha-iterations", o.alpha_iterations, "PSD-alpha* iterations")->check(kPositive)->capture_default_str();
  app.add_option("--gail-iterations", o.gail_iterations, "Iterations of GAIL, RAIL and each InfoGAIL* mode")
      ->check(kPositive)->capture_default_str();
  app.add_option("--learning-rate", o.learning_rate, "Adam learning rate of the policy (PSD runs)")
      ->check(kPositive)->capture_default_str();
  app.add_option("--alpha-learning-rate", o.alpha_learning_rate, "Adam learning rate of alpha (PSD-alpha*)")
      ->check(kPositive)->capture_default_str();
  app.add_option_function<std::string>(
         "--alpha-update",
         [&o](const std::string& v) { o.readings.set("alpha-update=" + v); },
         "PSD-alpha*'s step on alpha: ascent (adversarial, the default) or descent; the ablation row has the other "
         "(the same as --reading alpha-update=...)")
      ->check(CLI::IsMember({"ascent", "descent"}))
      ->default_str("ascent");
  app.add_option("--reg", o.lambda, "Quadratic regularisation weight lambda of the matching")->check(kPositive)->capture_default_str();
  add_deprecated_alias(app, "--lambda", "--reg", o.lambda)->check(kPositive);
  app.add_flag_callback(
      "--standardize-features", [&o] { o.readings.set("train-features=standardized"); },
      "The Algorithm 1 runs scale feature k by K / sigma_k of the training demonstrations (the paper: raw; the same as "
      "--reading train-features=standardized)");
  app.add_option("--rollouts", o.rollouts, "Rollouts per PSD iteration")->check(kPositive)->capture_default_str();
  app.add_option("--eval-rollouts", o.eval_rollouts, "Rollouts per policy for the evaluation")
      ->check(kPositive)->capture_default_str();
  app.add_option("--weights", o.num_weights, "Random simplex reward weights for the dominance rate")
      ->check(kPositive)->capture_default_str();
  app.add_flag("--resume", o.resume, "Continue from the checkpoints in <out>/checkpoints");
}

// Under mpirun only the root reports: the other ranks compute units for it.
bool reporting_rank() { return distributed::Communicator::world().is_root(); }

// Runs a policy-model experiment with a progress line and prints its summary.
template <class Run>
int run_policy(const std::string& name, experiments::PolicyExperimentOptions o, const Run& run) {
  if (!reporting_rank()) {
    run(o);
    return 0;
  }
  std::cerr << name << ": data " << (o.data_dir.empty() ? "regenerated in memory" : o.data_dir) << ", output " << o.out_dir << "\n";
  ProgressLine progress(name);
  // each learner's ETA from its own rate since its first report (learners run one after another or side by side)
  struct Seen {
    double seconds;
    int done;
  };
  std::map<std::string, Seen> first;
  std::mutex mutex;
  o.on_progress = [&](const std::string& learner, int it, int total, const std::string& detail) {
    std::lock_guard<std::mutex> lock(mutex);
    const Seen& f = first.try_emplace(learner, Seen{progress.seconds(), it}).first->second;
    const double eta = it > f.done ? (progress.seconds() - f.seconds) / (it - f.done) * (total - it) : 0.0;
    progress.update(it, total, learner + "  " + detail, eta);
  };
  const auto rep = run(o);
  progress.finish();
  print_report(rep.summary, rep.files);
  return 0;
}


}  // namespace

Runner add_reproduce(CLI::App& app) {
  app.require_subcommand(1);
  auto lava = std::make_shared<experiments::LavaWorldOptions>();
  auto pointbot = std::make_shared<experiments::PolicyExperimentOptions>(experiments::pointbot_options());
  auto reacher = std::make_shared<experiments::PolicyExperimentOptions>(experiments::reacher_options());

  auto* lw = app.add_subcommand("lava-world", "Table 1 and Figures 4-6 (Section 4.2): PSD against MaxEnt IRL, LPAL and BROIL");
  lava->out_dir = "results/lava_world";
  lw->add_option("--out", lava->out_dir, "Output folder")->capture_default_str();
  lw->add_option("--data", lava->data_dir, "Folder with candidates.csv and demos.csv (default: the shipped data/)")
      ->check(CLI::ExistingDirectory);
  lw->add_option("--seed", lava->seed, "Seed of splits, random reward weights and MCMC chains")->capture_default_str();
  lw->add_flag("--quick", lava->quick, "Reduced budget that finishes in seconds (3 splits, 200 weights)");
  lw->add_option("--jobs", lava->jobs, "Worker threads (0: all cores); results do not depend on it")
      ->check(kNonNegative)->capture_default_str();
  lw->add_option("--splits", lava->splits, "Random 12 + 12 train/test splits")->check(kPositive)->capture_default_str();
  lw->add_option("--weights", lava->num_weights, "Random simplex reward weights for the dominance rate")
      ->check(kPositive)->capture_default_str();
  lw->add_option("--broil-lambda", lava->broil_lambda, "BROIL's weight of the expected return")
      ->check(in_range(0.0, 1.0))->capture_default_str();
  lw->add_option("--broil-alpha", lava->broil_alpha, "BROIL's CVaR level in [0, 1)")
      ->check(in_range(0.0, 1.0, true))->capture_default_str();
  auto* pb = app.add_subcommand("pointbot", "Table 2's Point Bot rows, Figures 8, 11 and 12 (Section 4.3)");
  add_policy_options(*pb, *pointbot, experiments::ReadingScope::kPointBot);
  auto* re = app.add_subcommand("reacher", "Table 2's Reacher rows and Figure 8's Reacher panels (Section 4.3)");
  add_policy_options(*re, *reacher, experiments::ReadingScope::kReacher);

  return [=]() {
    if (pb->parsed()) {
      pointbot->validate();  // every option and reading before any work or output
      pointbot->readings.validate(experiments::ReadingScope::kPointBot);
      if (pointbot->data_dir.empty()) pointbot->data_dir = find_data_dir("pointbot");
      return run_policy("pointbot", *pointbot, experiments::run_pointbot);
    }
    if (re->parsed()) {
#ifdef PSD_WITH_REACHER
      reacher->validate();
      reacher->readings.validate(experiments::ReadingScope::kReacher);
      if (reacher->data_dir.empty()) reacher->data_dir = find_data_dir("reacher");
      if (reacher->data_dir.empty() || !std::filesystem::exists(reacher->data_dir + "/demos.csv"))
        throw UsageError("reacher: no demonstrations found (data/reacher/demos.csv); run psd generate reacher or pass --data");
      return run_policy("reacher", *reacher, experiments::run_reacher);
#else
      throw UsageError("reacher: this psd was built without MuJoCo (install libmujoco-dev)");
#endif
    }
    experiments::LavaWorldOptions o = *lava;
    if (o.data_dir.empty()) o.data_dir = find_data_dir("lava_world");
    if (!reporting_rank()) {
      experiments::run_lava_world(o);
      return 0;
    }
    std::cerr << "lava-world: data " << (o.data_dir.empty() ? "regenerated in memory" : o.data_dir) << ", output "
              << o.out_dir << "\n";
    ProgressLine progress("lava-world splits");
    o.on_progress = [&progress](int done, int total) { progress.update(done, total); };
    const auto rep = experiments::run_lava_world(o);
    progress.finish();
    print_report(rep.summary, rep.files);
    return 0;
  };
}

Runner add_study(CLI::App& app) {
  app.require_subcommand(1);
  auto* t2 = app.add_subcommand("table2",
                                "Table 2 under the headline reading, each reading of docs/readings.md alone and the all-literal "
                                "combination: study.csv, study_claims.csv, study.md, study_claims.png/.svg");
  struct Args {
    std::string env = "pointbot", out, data_dir;
    std::uint64_t seed = 0;
    int seeds = 5, jobs = 0, iterations = 0, alpha_iterations = 0, gail_iterations = 0, eval_rollouts = 0, weights = 0;
    bool quick = false;
    std::vector<std::string> readings;
  };
  auto a = std::make_shared<Args>();
  t2->add_option("--env", a->env, "pointbot or reacher")->check(CLI::IsMember({"pointbot", "reacher"}))->capture_default_str();
  t2->add_option("--out", a->out, "Output folder (default results/study_<env>); each reading in its own subfolder, units "
                                  "cached in <out>/cache");
  t2->add_option("--data", a->data_dir, "Folder with the demonstration files (default: the shipped data/)")
      ->check(CLI::ExistingDirectory);
  t2->add_option("--seed", a->seed, "First seed")->capture_default_str();
  t2->add_option("--seeds", a->seeds, "Seeds per reading")->check(kPositive)->capture_default_str();
  t2->add_option("--readings", a->readings,
                 "Only these study readings, comma-separated (headline, KEY=VALUE, all-literal; default: all)")
      ->delimiter(',');
  t2->add_flag("--quick", a->quick, "The experiments' reduced budgets");
  t2->add_option("--jobs", a->jobs, "Learners trained at once (0: all cores)")->check(kNonNegative)->capture_default_str();
  t2->add_option("--iterations", a->iterations, "PSD iterations (default: the experiment's)")->check(kPositive);
  t2->add_option("--alpha-iterations", a->alpha_iterations, "PSD-alpha* iterations (default: the experiment's)")->check(kPositive);
  t2->add_option("--gail-iterations", a->gail_iterations, "GAIL, RAIL, InfoGAIL* iterations (default: the experiment's)")
      ->check(kPositive);
  t2->add_option("--eval-rollouts", a->eval_rollouts, "Evaluation rollouts per policy (default: the experiment's)")->check(kPositive);
  t2->add_option("--weights", a->weights, "Random reward weights (default: the experiment's)")->check(kPositive);
  return [a]() {
    experiments::StudyOptions s;
    const bool reacher = a->env == "reacher";
    experiments::ExperimentRunner run;
    if (reacher) {
#ifdef PSD_WITH_REACHER
      s.experiment = experiments::reacher_options();
      run = experiments::run_reacher;
#else
      throw UsageError("--env reacher: this psd was built without MuJoCo (install libmujoco-dev)");
#endif
    } else {
      s.experiment = experiments::pointbot_options();
      run = experiments::run_pointbot;
    }
    s.scope = reacher ? experiments::ReadingScope::kReacher : experiments::ReadingScope::kPointBot;
    s.title = reacher ? "Reacher" : "Point Bot";
    s.only = a->readings;
    experiments::PolicyExperimentOptions& o = s.experiment;
    o.out_dir = a->out.empty() ? "results/study_" + a->env : a->out;
    o.data_dir = a->data_dir.empty() ? find_data_dir(a->env) : a->data_dir;
    if (reacher && (o.data_dir.empty() || !std::filesystem::exists(o.data_dir + "/demos.csv")))
      throw UsageError("--env reacher: no demonstrations found (data/reacher/demos.csv); run psd generate reacher or pass --data");
    o.seed = a->seed;
    o.seeds = a->seeds;
    o.quick = a->quick;
    o.jobs = a->jobs;
    if (a->iterations) o.iterations = a->iterations;
    if (a->alpha_iterations) o.alpha_iterations = a->alpha_iterations;
    if (a->gail_iterations) o.gail_iterations = a->gail_iterations;
    if (a->eval_rollouts) o.eval_rollouts = a->eval_rollouts;
    if (a->weights) o.num_weights = a->weights;
    s.validate();  // every option and reading before any work
    if (!reporting_rank()) {
      experiments::run_study(s, run);
      return 0;
    }
    std::cerr << "study table2 (" << a->env << "): output " << o.out_dir << "\n";
    ProgressLine progress("study");
    std::mutex mutex;
    o.on_progress = [&](const std::string& learner, int it, int total, const std::string& detail) {
      std::lock_guard<std::mutex> lock(mutex);
      progress.update(it, total, learner + "  " + detail);
    };
    const auto rep = experiments::run_study(s, run);
    progress.finish();
    print_report(rep.markdown, rep.files);
    return 0;
  };
}

Runner add_generate(CLI::App& app) {
  struct Args {
    std::string data_set, out, experts_dir, episode = "goal";
    std::uint64_t seed = 7;
    int expert_steps = 30000, checkpoint_every = 5000;
    bool reuse_experts = false, calibrate = false, resume = false;
#ifdef PSD_WITH_REACHER
    experiments::ReacherDemoOptions reacher;
#endif
  };
  auto args = std::make_shared<Args>();
  app.add_option("data_set", args->data_set,
                 "Data set to regenerate: lava-world (candidates.csv, demos.csv), pointbot (demos*.csv) or reacher "
                 "(SAC experts expert_*.json, demos*.csv)")
      ->required()
      ->check(CLI::IsMember({"lava-world", "pointbot", "reacher"}));
  app.add_option("--out", args->out, "Output folder (default data/<data set>)");
  app.add_option("--seed", args->seed, "pointbot, reacher: seed of the demonstrator (and of the SAC experts)")->capture_default_str();
  app.add_option("--expert-steps", args->expert_steps, "reacher: SAC environment steps per expert")->capture_default_str();
  app.add_flag("--reuse-experts", args->reuse_experts, "reacher: keep the experts already in the folder, regenerate only the demonstrations");
  app.add_option("--checkpoint-every", args->checkpoint_every,
                 "reacher: SAC steps between checkpoints in <out>/checkpoints (at the next episode end; 0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--resume", args->resume, "reacher: continue each expert from its checkpoint in <out>/checkpoints (the same expert, byte for byte)");
  app.add_option("--experts", args->experts_dir, "reacher, with --reuse-experts: the folder to read the experts from (default: --out)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--episode", args->episode, "pointbot: goal (episodes end at the goal) or fixed-horizon (docs/readings.md)")
      ->check(CLI::IsMember({"goal", "fixed-horizon"}))
      ->capture_default_str();
#ifdef PSD_WITH_REACHER
  app.add_option("--p-max", args->reacher.p_max, "reacher: expert probability of the first demonstration of a target")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option("--p-min", args->reacher.p_min, "reacher: expert probability of the last demonstration of a target")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  app.add_option_function<std::string>(
         "--mixing",
         [args](const std::string& v) {
           args->reacher.mixing = v == "per-step" ? experiments::ReacherMixing::kPerStep : experiments::ReacherMixing::kPerTrajectory;
         },
         "reacher: expert or random per step or per demonstration")
      ->check(CLI::IsMember({"per-step", "per-trajectory"}))
      ->default_str(experiments::to_string(experiments::ReacherDemoOptions{}.mixing));
  app.add_flag("--sampled-expert", args->reacher.sampled_expert, "reacher: sample the expert's Gaussian instead of its mean action");
#endif
  app.add_flag("--calibrate", args->calibrate,
               "reacher: also write calibration.csv, the demonstration statistics of the generator's grid (docs/reacher.md); "
               "pointbot: also calibration.csv and calibrated/, the demonstrator nearest the paper's Demonstrations row "
               "(docs/readings.md, demos=calibrated)");
  return [args]() {
    if (!args->experts_dir.empty() && !args->reuse_experts) throw UsageError("--experts: needs --reuse-experts");
    if (args->resume && args->reuse_experts) throw UsageError("--resume: resumes training the experts; --reuse-experts trains none");
    if (args->resume && args->data_set != "reacher") throw UsageError("--resume: for reacher only (the other data sets train nothing)");
    if (args->data_set == "reacher") {
#ifdef PSD_WITH_REACHER
      args->reacher.validate();  // before any expert trains
      const std::string dir = args->out.empty() ? "data/reacher" : args->out;
      std::filesystem::create_directories(dir);
      const env::Reacher env;
      std::vector<algo::SacActor> experts;
      std::string report = "target,episode,final_distance\n";
      for (int target = 0; target < 2; ++target) {
        const std::string path = dir + (target == 0 ? "/expert_red.json" : "/expert_yellow.json");
        if (args->reuse_experts) {
          const std::string from = args->experts_dir.empty() ? dir : args->experts_dir;
          experts.push_back(algo::SacActor::load(from + (target == 0 ? "/expert_red.json" : "/expert_yellow.json")));
        } else {
          ProgressLine progress(std::string("SAC expert ") + (target == 0 ? "red" : "yellow"));
          experiments::ExpertCheckpoints checkpoints;
          if (args->checkpoint_every > 0 || args->resume) {
            std::filesystem::create_directories(dir + "/checkpoints");
            checkpoints.path = dir + (target == 0 ? "/checkpoints/sac_red.json" : "/checkpoints/sac_yellow.json");
            checkpoints.every = args->checkpoint_every;
            checkpoints.resume = args->resume && std::filesystem::exists(checkpoints.path);
          }
          auto r = experiments::train_reacher_expert(env, target, args->seed + static_cast<std::uint64_t>(target),
                                                     args->expert_steps, [&](const algo::SacProgress& p) {
            progress.update(p.step, args->expert_steps, fmt::format("return {:.2f}  alpha {:.3f}", p.last_return, p.alpha));
          }, checkpoints);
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
      write_file_atomic(dir + "/expert_final_distances.csv", report);
      if (args->calibrate) {
        const auto grid = experiments::calibrate_reacher_demos(env, experts[0], experts[1],
                                                               experiments::reacher_calibration_schedules(), 1000, 5);
        write_file_atomic(dir + "/calibration.csv", experiments::calibration_csv(grid));
        const auto& best = grid.front();
        std::cout << fmt::format("calibration: {} nearest to the paper's Demonstrations row (0, .144, .333): p {}..{}, {}, {} "
                                 "expert actions: Pareto {:.3f} / {:.3f} / {:.3f}; wrote {}/calibration.csv\n",
                                 best.eligible() ? "the eligible point (positive within-mode correlations)" : "no eligible point; the point",
                                 best.options.p_max, best.options.p_min, to_string(best.options.mixing),
                                 best.options.sampled_expert ? "sampled" : "mean", best.mean.pareto_min, best.mean.pareto_avg,
                                 best.mean.pareto_max, dir);
      }
      experiments::write_demonstrations(experiments::make_reacher_demos(env, experts[0], experts[1], args->seed, args->reacher),
                                        env, dir, "demos");
      experiments::write_demonstrations(
          experiments::make_reacher_demos(env, experts[0], experts[1], args->seed + 1, args->reacher), env, dir, "demos_withheld");
      std::cout << "wrote " << dir << (args->experts_dir.empty() ? "/expert_red.json, expert_yellow.json, " : "/")
                << "expert_final_distances.csv, demos.csv, demos_withheld.csv (seed + 1) and their _steps.csv\n";
      return 0;
#else
      throw UsageError("reacher: this psd was built without MuJoCo (install libmujoco-dev)");
#endif
    }
    if (args->data_set == "pointbot") {
      const experiments::Episode episode = args->episode == "goal" ? experiments::Episode::kGoal : experiments::Episode::kFixedHorizon;
      const std::string sub = experiments::pointbot_data_subdir(episode);
      const std::string dir = args->out.empty() ? (sub.empty() ? "data/pointbot" : "data/pointbot/" + sub) : args->out;
      const env::PointBot& bot = experiments::pointbot_environment(episode);
      if (args->calibrate) {
        if (episode != experiments::Episode::kGoal) throw UsageError("--calibrate: for --episode goal only");
        const auto grid = experiments::calibrate_pointbot_demos(bot, experiments::pointbot_calibration_noise(),
                                                                experiments::pointbot_calibration_jitter(), 1000, 5);
        std::filesystem::create_directories(dir);
        write_file_atomic(dir + "/calibration.csv", experiments::pointbot_calibration_csv(grid));
        const auto& best = grid.front();
        const std::string cal = dir + "/" + experiments::kPointBotCalibratedDir;
        experiments::write_demonstrations(experiments::make_pointbot_demos(bot, args->seed, best.options), bot, cal, "demos");
        experiments::write_demonstrations(experiments::make_pointbot_demos(bot, args->seed + 1, best.options), bot, cal,
                                          "demos_withheld");
        experiments::write_demonstrations(experiments::make_pointbot_demos(bot, args->seed, true), bot, cal, "demos_noisy");
        std::cout << fmt::format("calibration: action noise {}, waypoint jitter {}: leave-one-out Pareto {:.3f} / {:.3f} / {:.3f} "
                                 "(the paper's row .000 / .222 / .444); wrote {}/calibration.csv and {}/\n",
                                 best.options.action_noise, best.options.waypoint_jitter, best.pareto_min, best.pareto_avg,
                                 best.pareto_max, dir, cal);
      }
      experiments::write_demonstrations(experiments::make_pointbot_demos(bot, args->seed, false), bot, dir, "demos");
      experiments::write_demonstrations(experiments::make_pointbot_demos(bot, args->seed + 1, false), bot, dir, "demos_withheld");
      experiments::write_demonstrations(experiments::make_pointbot_demos(bot, args->seed, true), bot, dir, "demos_noisy");
      std::cout << "wrote " << dir << "/demos.csv, demos_withheld.csv (seed + 1), demos_noisy.csv and their _steps.csv\n";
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
