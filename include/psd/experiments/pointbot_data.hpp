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
#include "psd/experiments/registry.hpp"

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

// docs/data.md's distance of a Demonstrations row to the paper's:
// max(|min - m*| / 0.05, |avg - a*| / 0.05, |max - x*| / 0.06); <= 1 meets the bar.
double paper_row_distance(double min, double avg, double max, const double (&paper)[3]);

// The click demonstrator's ten demonstrations (env::click_demonstrations) for a seed.
Demonstrations make_click_demos(const env::PointBot& bot, std::uint64_t seed, const env::ClickDemonstratorOptions& options,
                                int* redraws = nullptr);

// One point of docs/data.md's grid for the paper-like set: the leave-one-out
// row of `draws` training sets (seeds first_seed, first_seed + 1, ...),
// its mean, the spread of the average over the draws, and its distance.
struct ClickCalibrationPoint {
  env::ClickDemonstratorOptions options;
  double pareto_min = 0, pareto_avg = 0, pareto_max = 0;  // means over the draws
  double avg_sd = 0;                                      // population sd of the average over the draws
  double distance = 0;                                    // paper_row_distance of the means
  int redraws = 0;                                        // demonstrations drawn again (the goal not reached), summed
};
// docs/data.md's grid in its order: spread x partial avoiders x click noise.
std::vector<env::ClickDemonstratorOptions> click_calibration_grid();
// Every grid point, sorted by docs/data.md's rule (distance, then avg_sd,
// then grid order). Demonstration statistics alone.
std::vector<ClickCalibrationPoint> calibrate_click_demonstrator(const env::PointBot& bot,
                                                                const std::vector<env::ClickDemonstratorOptions>& grid,
                                                                std::uint64_t first_seed, int draws);
std::string click_calibration_csv(const std::vector<ClickCalibrationPoint>& points);

// psd generate pointbot --paper-like: docs/data.md's rule carried out.
// Calibrates on seeds 1000.. (5 draws), replicates the chosen point on
// seeds 2000.. (5 sets), and writes into `dir` the training (seed 7),
// withheld (seed 8) and noisy (seed 7: click noise x 3, spread + 15) sets,
// calibration.csv (the grid, sorted) and replication.csv (the 5 rows).
struct PaperLikeReport {
  ClickCalibrationPoint chosen;
  std::vector<ClickCalibrationPoint> replications;  // one per replicated set (draws = 1 each)
  double replicated_distance = 0;                   // the mean of their distances
  std::vector<std::string> files;
};
PaperLikeReport write_paper_like_pointbot(const env::PointBot& bot, const std::string& dir);

// The click demonstrator's options docs/data.md's rule chose (the front of
// data/pointbot/paper_like/calibration.csv, checked by a test): the
// demonstrator of the headline set and of its in-memory draws.
env::ClickDemonstratorOptions paper_like_click_options();
// The noisy set's demonstrator for Figure 12: click noise x 3, spread + 15 (docs/data.md).
env::ClickDemonstratorOptions paper_like_noisy_options(env::ClickDemonstratorOptions options);


// `psd generate pointbot` (the registry entry's generate): the scripted set
// (demos, demos_withheld with seed + 1, demos_noisy) into options.out, and with
// options.calibrate the calibration grid and calibrated/, with
// options.paper_like write_paper_like_pointbot's paper_like/.
GenerateReport generate_pointbot_data(const GenerateOptions& options);

}  // namespace psd::experiments
