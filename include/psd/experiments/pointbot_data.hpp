#pragma once
// The Point Bot demonstrations of `psd reproduce pointbot` (data/pointbot/):
// the scripted demonstrator's routes (env::pointbot_demonstrations), labelled
// by mode (avoid | oblivious), stored with write_demonstrations().
#include <cstdint>

#include <string>
#include <vector>

#include "psd/env/point_bot.hpp"
#include "psd/env/pointbot_demonstrator.hpp"
#include "psd/experiments/data_sets.hpp"
#include "psd/experiments/demonstrations.hpp"

namespace psd::experiments {

// The seeds of the shipped sets: training (demos, demos_noisy) and the
// withheld evaluation set (demos_withheld), the same generator.
inline constexpr std::uint64_t kPointBotTrainingSeed = 7, kPointBotWithheldSeed = 8;

// The scripted demonstrations for a seed; noisy: the noisier demonstrator of Figure 12.
Demonstrations make_pointbot_demos(const env::PointBot& bot, std::uint64_t seed, bool noisy);
Demonstrations make_pointbot_demos(const env::PointBot& bot, std::uint64_t seed, const env::DemonstratorOptions& options);

// The paper's Point Bot Demonstrations row (Pareto min, avg, max), which fits
// the 10 training demonstrations scored leave-one-out (docs/readings.md).
inline constexpr double kPaperPointBotDemonstrationsRow[3] = {0.000, 0.222, 0.444};

// One point of the calibration grid of the reading demos=calibrated: the
// demonstrator's options and the leave-one-out Pareto dominance of its
// training sets, averaged over `draws` seeds (seed, seed + 1, ...).
struct PointBotCalibrationPoint {
  env::DemonstratorOptions options;
  double pareto_min = 0, pareto_avg = 0, pareto_max = 0;
  double distance = 0;  // |min - 0| + |avg - 0.222| + |max - 0.444|
};

// Every (action noise, waypoint jitter) pair of the grid, sorted by distance:
// the front is the calibrated demonstrator. Demonstration statistics alone.
std::vector<PointBotCalibrationPoint> calibrate_pointbot_demos(const env::PointBot& bot, const std::vector<double>& action_noise,
                                                               const std::vector<double>& waypoint_jitter, std::uint64_t seed,
                                                               int draws);
// The grid of psd generate pointbot --calibrate.
std::vector<double> pointbot_calibration_noise();
std::vector<double> pointbot_calibration_jitter();
// calibration.csv: one row per grid point
std::string pointbot_calibration_csv(const std::vector<PointBotCalibrationPoint>& points);


}  // namespace psd::experiments
