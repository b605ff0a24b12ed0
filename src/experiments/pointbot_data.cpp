#include "psd/experiments/pointbot_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "psd/core/error.hpp"
#include "psd/dominance/pareto.hpp"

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

}  // namespace psd::experiments
