#include "psd/experiments/pointbot_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include <filesystem>

#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/experiments/pointbot.hpp"

namespace psd::experiments {

namespace {
Demonstrations to_demonstrations(std::vector<env::Demonstration>&& demos) {
  Demonstrations out;
  int index = 0;
  for (auto& d : demos) {
    out.ids.push_back(d.route + "-" + std::to_string(index++));
    out.labels.push_back(d.label);
    out.trajectories.push_back(std::move(d.trajectory));
  }
  return out;
}
}  // namespace

Demonstrations make_pointbot_demos(const env::PointBot& bot, std::uint64_t seed, bool noisy) {
  return to_demonstrations(env::pointbot_demonstrations(bot, seed, noisy));
}

Demonstrations make_pointbot_demos(const env::PointBot& bot, std::uint64_t seed, const env::DemonstratorOptions& options) {
  return to_demonstrations(env::pointbot_demonstrations(bot, seed, options));
}

std::vector<double> pointbot_calibration_noise() { return {0.05, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0}; }
std::vector<double> pointbot_calibration_jitter() { return {0, 5, 15, 30, 45}; }

std::vector<PointBotCalibrationPoint> calibrate_pointbot_demos(const env::PointBot& bot, const std::vector<double>& action_noise,
                                                               const std::vector<double>& waypoint_jitter, std::uint64_t seed,
                                                               int draws) {
  if (draws < 1 || action_noise.empty() || waypoint_jitter.empty())
    throw InvalidArgument("calibrate_pointbot_demos: needs a grid and draws >= 1");
  std::vector<PointBotCalibrationPoint> grid;
  for (double noise : action_noise)
    for (double jitter : waypoint_jitter) {
      PointBotCalibrationPoint p;
      p.options.action_noise = noise;
      p.options.waypoint_jitter = jitter;
      for (int d = 0; d < draws; ++d) {
        const Demonstrations demos = make_pointbot_demos(bot, seed + static_cast<std::uint64_t>(d), p.options);
        const auto loo = dominance::leave_one_out_pareto_dominance(env::feature_set(bot, demos.trajectories), Sense::kCost);
        p.pareto_min += loo.min / draws;
        p.pareto_avg += loo.avg / draws;
        p.pareto_max += loo.max / draws;
      }
      const double* paper = kPaperPointBotDemonstrationsRow;
      p.distance = std::abs(p.pareto_min - paper[0]) + std::abs(p.pareto_avg - paper[1]) + std::abs(p.pareto_max - paper[2]);
      grid.push_back(p);
    }
  std::stable_sort(grid.begin(), grid.end(), [](const auto& a, const auto& b) { return a.distance < b.distance; });
  return grid;
}

std::string pointbot_calibration_csv(const std::vector<PointBotCalibrationPoint>& points) {
  std::string t = "action_noise,waypoint_jitter,pareto_min,pareto_avg,pareto_max,distance\n";
  for (const auto& p : points)
    t += fmt::format("{},{},{:.4f},{:.4f},{:.4f},{:.4f}\n", p.options.action_noise, p.options.waypoint_jitter, p.pareto_min,
                     p.pareto_avg, p.pareto_max, p.distance);
  return t;
}

env::ClickDemonstratorOptions paper_like_noisy_options(env::ClickDemonstratorOptions o) {
  o.click_noise *= 3;
  o.waypoint_spread += 15;
  return o;
}

double paper_row_distance(double min, double avg, double max, const double (&paper)[3]) {
  return std::max({std::abs(min - paper[0]) / 0.05, std::abs(avg - paper[1]) / 0.05, std::abs(max - paper[2]) / 0.06});
}

Demonstrations make_click_demos(const env::PointBot& bot, std::uint64_t seed, const env::ClickDemonstratorOptions& options,
                                int* redraws) {
  return to_demonstrations(env::click_demonstrations(bot, seed, options, redraws));
}

env::ClickDemonstratorOptions paper_like_click_options() {
  env::ClickDemonstratorOptions o;
  o.waypoint_spread = 0;
  o.partial_avoiders = 0;
  o.click_noise = 0;
  return o;
}

std::vector<env::ClickDemonstratorOptions> click_calibration_grid() {
  std::vector<env::ClickDemonstratorOptions> grid;
  for (double spread : {0.0, 5.0, 10.0, 15.0, 20.0, 30.0})
    for (int partial : {0, 1, 2, 3})
      for (double noise : {0.0, 2.0, 5.0, 10.0, 20.0}) {
        env::ClickDemonstratorOptions o;
        o.waypoint_spread = spread;
        o.partial_avoiders = partial;
        o.click_noise = noise;
        grid.push_back(o);
      }
  return grid;
}

namespace {
ClickCalibrationPoint click_point(const env::PointBot& bot, const env::ClickDemonstratorOptions& options, std::uint64_t first_seed,
                                  int draws) {
  ClickCalibrationPoint p;
  p.options = options;
  std::vector<double> avgs;
  for (int d = 0; d < draws; ++d) {
    const Demonstrations demos = make_click_demos(bot, first_seed + static_cast<std::uint64_t>(d), options, &p.redraws);
    const auto loo = dominance::leave_one_out_pareto_dominance(env::feature_set(bot, demos.trajectories), Sense::kCost);
    p.pareto_min += loo.min / draws;
    p.pareto_avg += loo.avg / draws;
    p.pareto_max += loo.max / draws;
    avgs.push_back(loo.avg);
  }
  for (double a : avgs) p.avg_sd += (a - p.pareto_avg) * (a - p.pareto_avg) / draws;
  p.avg_sd = std::sqrt(p.avg_sd);
  p.distance = paper_row_distance(p.pareto_min, p.pareto_avg, p.pareto_max, kPaperPointBotDemonstrationsRow);
  return p;
}
}  // namespace

std::vector<ClickCalibrationPoint> calibrate_click_demonstrator(const env::PointBot& bot,
                                                                const std::vector<env::ClickDemonstratorOptions>& grid,
                                                                std::uint64_t first_seed, int draws) {
  if (draws < 1 || grid.empty()) throw InvalidArgument("calibrate_click_demonstrator: needs a grid and draws >= 1");
  std::vector<ClickCalibrationPoint> points;
  for (const auto& o : grid) points.push_back(click_point(bot, o, first_seed, draws));
  // docs/data.md's tie rule: the distance, then the spread of the average, then the grid's order (a stable sort)
  std::stable_sort(points.begin(), points.end(), [](const ClickCalibrationPoint& a, const ClickCalibrationPoint& b) {
    if (a.distance != b.distance) return a.distance < b.distance;
    return a.avg_sd < b.avg_sd;
  });
  return points;
}

std::string click_calibration_csv(const std::vector<ClickCalibrationPoint>& points) {
  std::string t = "waypoint_spread,partial_avoiders,click_noise,pareto_min,pareto_avg,pareto_max,pareto_avg_sd,distance,redraws\n";
  for (const auto& p : points)
    t += fmt::format("{},{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{}\n", p.options.waypoint_spread, p.options.partial_avoiders,
                     p.options.click_noise, p.pareto_min, p.pareto_avg, p.pareto_max, p.avg_sd, p.distance, p.redraws);
  return t;
}

PaperLikeReport write_paper_like_pointbot(const env::PointBot& bot, const std::string& dir) {
  PaperLikeReport r;
  const std::vector<ClickCalibrationPoint> grid = calibrate_click_demonstrator(bot, click_calibration_grid(), 1000, 5);
  r.chosen = grid.front();
  for (std::uint64_t s = 2000; s < 2005; ++s) {
    r.replications.push_back(click_point(bot, r.chosen.options, s, 1));
    r.replicated_distance += r.replications.back().distance / 5;
  }
  std::filesystem::create_directories(dir);
  write_file_atomic(dir + "/calibration.csv", click_calibration_csv(grid));
  std::string rep = "seed,pareto_min,pareto_avg,pareto_max,distance,redraws\n";
  for (std::size_t i = 0; i < r.replications.size(); ++i) {
    const auto& p = r.replications[i];
    rep += fmt::format("{},{:.6f},{:.6f},{:.6f},{:.6f},{}\n", 2000 + i, p.pareto_min, p.pareto_avg, p.pareto_max, p.distance, p.redraws);
  }
  write_file_atomic(dir + "/replication.csv", rep);
  const env::ClickDemonstratorOptions noisy = paper_like_noisy_options(r.chosen.options);
  write_demonstrations(make_click_demos(bot, kPointBotTrainingSeed, r.chosen.options), bot, dir, "demos");
  write_demonstrations(make_click_demos(bot, kPointBotWithheldSeed, r.chosen.options), bot, dir, "demos_withheld");
  write_demonstrations(make_click_demos(bot, kPointBotTrainingSeed, noisy), bot, dir, "demos_noisy");
  for (const char* f : {"calibration.csv", "replication.csv", "demos.csv", "demos_steps.csv", "demos_withheld.csv",
                        "demos_withheld_steps.csv", "demos_noisy.csv", "demos_noisy_steps.csv"})
    r.files.push_back(dir + "/" + f);
  return r;
}

GenerateReport generate_pointbot_data(const GenerateOptions& o) {
  o.validate();
  GenerateReport r;
  const std::string dir = !o.out.empty() ? o.out
                          : std::string("data/") + env::kPointBotName + (o.end_at_goal ? "" : std::string("/") + kPointBotFixedHorizonDir);
  const env::PointBot& bot = pointbot_environment({{"end_at_goal", o.end_at_goal}});
  if (o.paper_like) {
    const PaperLikeReport p = write_paper_like_pointbot(bot, dir + "/" + kPointBotPaperLikeDir);
    const auto& c = p.chosen;
    r.messages.push_back(fmt::format("paper-like: spread {}, partial avoiders {}, click noise {}: leave-one-out Pareto {:.3f} / {:.3f} / "
                                     "{:.3f} over 5 draws (d = {:.2f}); replicated on 5 sets: d = {:.2f} on average (the paper's "
                                     "row .000 / .222 / .444); wrote {}/{}/",
                                     c.options.waypoint_spread, c.options.partial_avoiders, c.options.click_noise, c.pareto_min,
                                     c.pareto_avg, c.pareto_max, c.distance, p.replicated_distance, dir, kPointBotPaperLikeDir));
    r.files.insert(r.files.end(), p.files.begin(), p.files.end());
  }
  if (o.calibrate) {
    const auto grid = calibrate_pointbot_demos(bot, pointbot_calibration_noise(), pointbot_calibration_jitter(), 1000, 5);
    std::filesystem::create_directories(dir);
    write_file_atomic(dir + "/calibration.csv", pointbot_calibration_csv(grid));
    const auto& best = grid.front();
    const std::string cal = dir + "/" + kPointBotCalibratedDir;
    write_demonstrations(make_pointbot_demos(bot, o.seed, best.options), bot, cal, "demos");
    write_demonstrations(make_pointbot_demos(bot, o.seed + 1, best.options), bot, cal, "demos_withheld");
    write_demonstrations(make_pointbot_demos(bot, o.seed, true), bot, cal, "demos_noisy");
    r.messages.push_back(fmt::format("calibration: action noise {}, waypoint jitter {}: leave-one-out Pareto {:.3f} / {:.3f} / {:.3f} "
                                     "(the paper's row .000 / .222 / .444); wrote {}/calibration.csv and {}/",
                                     best.options.action_noise, best.options.waypoint_jitter, best.pareto_min, best.pareto_avg,
                                     best.pareto_max, dir, cal));
    r.files.push_back(dir + "/calibration.csv");
  }
  write_demonstrations(make_pointbot_demos(bot, o.seed, false), bot, dir, "demos");
  write_demonstrations(make_pointbot_demos(bot, o.seed + 1, false), bot, dir, "demos_withheld");
  write_demonstrations(make_pointbot_demos(bot, o.seed, true), bot, dir, "demos_noisy");
  r.messages.push_back("wrote " + dir + "/demos.csv, demos_withheld.csv (seed + 1), demos_noisy.csv and their _steps.csv");
  for (const char* f : {"demos.csv", "demos_steps.csv", "demos_withheld.csv", "demos_withheld_steps.csv", "demos_noisy.csv",
                        "demos_noisy_steps.csv"})
    r.files.push_back(dir + "/" + f);
  return r;
}

}  // namespace psd::experiments
