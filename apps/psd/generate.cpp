// psd generate <data set>: the shipped data sets regenerated (Lava World's
// candidates and demonstrations, Point Bot's demonstrator, the Reacher's SAC
// experts and demonstrations, with their calibration grids).
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "progress.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/env/point_bot.hpp"
#include "psd/env/reacher.hpp"
#include "psd/experiments/lava_world_data.hpp"
#include "psd/experiments/pointbot.hpp"
#include "psd/experiments/pointbot_data.hpp"
#include "psd/experiments/data_sets.hpp"
#ifdef PSD_WITH_REACHER
#include "psd/experiments/reacher_data.hpp"
#endif

namespace psd::cli {

Runner add_generate(CLI::App& app) {
  struct Args {
    std::string data_set, out, experts_dir, episode = "goal";
    std::uint64_t seed = 7;
    double layout = 0;  // reacher: targets at +-layout degrees (0: the shipped layout)
    int expert_steps = 30000, checkpoint_every = 5000;
    bool reuse_experts = false, calibrate = false, resume = false, paper_like = false;
#ifdef PSD_WITH_REACHER
    experiments::ReacherDemoOptions reacher;
#endif
  };
  auto args = std::make_shared<Args>();
  app.add_option("data_set", args->data_set,
                 "Data set to regenerate: lava-world (candidates.csv, demos.csv), pointbot (demos*.csv) or reacher "
                 "(SAC experts expert_*.json, demos*.csv)")
      ->required()
      ->check(CLI::IsMember({"lava-world", env::kPointBotName, env::kReacherName}));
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
  app.add_option_function<std::string>(
         "--expert-action", [args](const std::string& v) { args->reacher.sampled_expert = v == "sampled"; },
         "reacher: the expert's action, a sample of its Gaussian or its mean (tanh of the mean)")
      ->check(CLI::IsMember({"sampled", "mean"}))
      ->default_str(experiments::ReacherDemoOptions{}.sampled_expert ? "sampled" : "mean");
  app.add_option("--layout", args->layout,
                 "reacher: the targets at +-ANGLE degrees from the arm's start direction, radius 0.15 (docs/data.md's "
                 "layouts; default: the shipped layout)")
      ->check(CLI::Range(1.0, 179.0));
#endif
  app.add_flag("--calibrate", args->calibrate,
               "reacher: also write calibration.csv, the demonstration statistics of the generator's grid (docs/reacher.md); "
               "pointbot: also calibration.csv and calibrated/, the demonstrator nearest the paper's Demonstrations row "
               "(docs/readings.md, demos=calibrated)");
  app.add_flag("--paper-like", args->paper_like,
               "pointbot: also paper_like/, the click demonstrator calibrated by docs/data.md's rule, with calibration.csv "
               "and replication.csv; reacher (with --layout): instead of the scheduled set, paper_like/ with its experts, "
               "docs/data.md's layout check and grid (calibration.csv), replication.csv and the rule's demonstrations");
  return [args]() {
    if (!args->experts_dir.empty() && !args->reuse_experts) throw UsageError("--experts: needs --reuse-experts");
    if (args->resume && args->reuse_experts) throw UsageError("--resume: resumes training the experts; --reuse-experts trains none");
    if (args->resume && args->data_set != env::kReacherName) throw UsageError("--resume: for reacher only (the other data sets train nothing)");
    if (args->data_set == env::kReacherName) {
#ifdef PSD_WITH_REACHER
      args->reacher.validate();  // before any expert trains
      if (args->paper_like && args->layout <= 0)
        throw UsageError("--paper-like: reacher needs --layout (docs/data.md's symmetric targets)");
      const std::string dir = args->out.empty() ? std::string("data/") + env::kReacherName : args->out;
      // --paper-like writes nothing into <out> itself: its set, experts and checks go to <out>/paper_like
      const std::string into = args->paper_like ? dir + "/" + experiments::kReacherPaperLikeDir : dir;
      std::filesystem::create_directories(into);
      const env::Reacher env(args->layout > 0 ? env::symmetric_reacher_layout(args->layout) : env::ReacherSpec{});
      std::vector<algo::SacActor> experts;
      std::string report = "target,episode,final_distance\n";
      for (int target = 0; target < 2; ++target) {
        const std::string path = into + (target == 0 ? "/expert_red.json" : "/expert_yellow.json");
        if (args->reuse_experts) {
          const std::string from = args->experts_dir.empty() ? dir : args->experts_dir;
          experts.push_back(algo::SacActor::load(from + (target == 0 ? "/expert_red.json" : "/expert_yellow.json")));
        } else {
          ProgressLine progress(std::string("SAC expert ") + (target == 0 ? "red" : "yellow"));
          experiments::ExpertCheckpoints checkpoints;
          if (args->checkpoint_every > 0 || args->resume) {
            std::filesystem::create_directories(into + "/checkpoints");
            checkpoints.path = into + (target == 0 ? "/checkpoints/sac_red.json" : "/checkpoints/sac_yellow.json");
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
      write_file_atomic(into + "/expert_final_distances.csv", report);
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
      if (args->paper_like) {
        // the set beside the experts it was drawn from
        experts[0].save(into + "/expert_red.json");
        experts[1].save(into + "/expert_yellow.json");
        const auto r = experiments::write_paper_like_reacher(env, experts[0], experts[1], into);
        const auto& best = r.chosen;
        std::cout << fmt::format("paper-like: cross-mode dominance of the experts {:.4f} / {:.4f}; nearest shared p {}, {}, "
                                 "{} expert actions: Pareto {:.3f} / {:.3f} / {:.3f} (d = {:.2f}); replicated over 5 pairs: "
                                 "mean d = {:.2f}\nwrote {}\n",
                                 r.layout.red_dominates_yellow, r.layout.yellow_dominates_red, best.options.p_max,
                                 to_string(best.options.mixing), best.options.sampled_expert ? "sampled" : "mean",
                                 best.mean.pareto_min, best.mean.pareto_avg, best.mean.pareto_max, best.distance,
                                 r.replicated_distance, fmt::join(r.files, ", "));
        return 0;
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
    if (args->data_set == env::kPointBotName) {
      const bool end_at_goal = args->episode == "goal";
      const std::string dir = args->out.empty() ? std::string("data/") + env::kPointBotName +
                                                      (end_at_goal ? "" : std::string("/") + experiments::kPointBotFixedHorizonDir)
                                                : args->out;
      const env::PointBot& bot = experiments::pointbot_environment({{"end_at_goal", end_at_goal}});
      if (args->paper_like) {
        if (!end_at_goal) throw UsageError("--paper-like: for --episode goal only (the demonstrator stops at the goal)");
        const auto r = experiments::write_paper_like_pointbot(bot, dir + "/" + experiments::kPointBotPaperLikeDir);
        const auto& c = r.chosen;
        std::cout << fmt::format("paper-like: spread {}, partial avoiders {}, click noise {}: leave-one-out Pareto {:.3f} / {:.3f} / "
                                 "{:.3f} over 5 draws (d = {:.2f}); replicated on 5 sets: d = {:.2f} on average (the paper's "
                                 "row .000 / .222 / .444); wrote {}/{}/\n",
                                 c.options.waypoint_spread, c.options.partial_avoiders, c.options.click_noise, c.pareto_min,
                                 c.pareto_avg, c.pareto_max, c.distance, r.replicated_distance, dir,
                                 experiments::kPointBotPaperLikeDir);
      }
      if (args->calibrate) {
        if (!end_at_goal) throw UsageError("--calibrate: for --episode goal only");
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
