#pragma once
// The Reacher experts and demonstrations (data/reacher/): one SAC expert per
// target, and demonstrations per target that mix the expert with a uniformly
// random policy, "sampled with complementary probabilities" (Section 4.3),
// with the generator's free parameters calibrated on demonstration
// statistics alone (docs/reacher.md). Requires MuJoCo.
#include <cstdint>
#include <string>
#include <vector>

#include "psd/algo/sac.hpp"
#include "psd/env/reacher.hpp"
#include "psd/experiments/demonstration_statistics.hpp"
#include "psd/experiments/demonstrations.hpp"
#include "psd/experiments/registry.hpp"

namespace psd::experiments {

inline constexpr int kReacherExpertHidden = 256;
// Table 2's Demonstrations row for Reacher (Pareto min, avg, max): the calibration target.
inline constexpr double kPaperDemonstrationsRow[3] = {0.000, 0.144, 0.333};

// Where an expert's SAC checkpoints go (algo::SacOptions' checkpoint fields).
struct ExpertCheckpoints {
  std::string path;   // empty: none
  int every = 0;      // environment steps between checkpoints
  bool resume = false;  // continue from `path`
};

// SAC on the reward -(distance to the target) - ||a||^2; target 0 red, 1 yellow.
algo::SacResult train_reacher_expert(const env::Reacher& env, int target, std::uint64_t seed, int steps,
                                      const std::function<void(const algo::SacProgress&)>& on_progress = {},
                                      const ExpertCheckpoints& checkpoints = {});

// Final fingertip distance to the target over `episodes` deterministic episodes.
std::vector<double> expert_final_distances(const env::Reacher& env, const algo::SacActor& actor, int target, int episodes,
                                           std::uint64_t seed);

enum class ReacherMixing {
  kPerStep,        // at every step the expert's action with probability p, else a uniform random one
  kPerTrajectory,  // the whole demonstration from the expert with probability p, else from the random policy
};

// The generator's free parameters. Demonstration i of a target uses the
// expert probability p_i = p_max - (p_max - p_min) i / (per_target - 1).
// The defaults are the calibrated choice (docs/reacher.md).
struct ReacherDemoOptions {
  double p_max = 1.0, p_min = 0.7;
  ReacherMixing mixing = ReacherMixing::kPerStep;
  bool sampled_expert = true;  // the expert's action: a sample of its Gaussian (true) or tanh(mean)
  int per_target = 15;          // the paper's 15 per mode
  void validate() const;
};

// per_target demonstrations per target (labels red | yellow, ids <label>-<i>).
// Stored with write_demonstrations(); the withheld set is the same call with
// another seed (psd generate reacher uses seed + 1). expert_fraction, when
// given, receives per demonstration the share of its steps that took the
// expert's action.
Demonstrations make_reacher_demos(const env::Reacher& env, const algo::SacActor& red, const algo::SacActor& yellow,
                                  std::uint64_t seed, const ReacherDemoOptions& options = {},
                                  std::vector<double>* expert_fraction = nullptr);

// One point of the calibration grid: its options and the demonstration
// statistics averaged over `pairs` (training seed s, withheld seed s + 1)
// draws with s = seed, seed + 2, ...
struct ReacherCalibrationPoint {
  ReacherDemoOptions options;
  DemonstrationStatistics mean;  // pareto_* and per-mode correlation / undominated shares, averaged
  double distance = 0;           // |min - 0| + |avg - 0.144| + |max - 0.333|: to the paper's Demonstrations row
  double avg_sd = 0;             // population sd of the average over the pairs (docs/data.md's tie rule)
  // within each mode the features correlate positively: a worse demonstration is worse in both
  bool eligible() const {
    for (double c : mean.correlation)
      if (!(c > 0)) return false;
    return true;
  }
};

// One grid point: `options` evaluated over `pairs` (training, withheld) draws
// with seeds (seed, seed + 1), (seed + 2, seed + 3), ...; distance: the L1
// distance to the paper's row (calibrate_reacher_demos' rule).
ReacherCalibrationPoint reacher_calibration_point(const env::Reacher& env, const algo::SacActor& red,
                                                  const algo::SacActor& yellow, const ReacherDemoOptions& options,
                                                  std::uint64_t seed, int pairs);
// Every combination of the (p_max, p_min) schedules, mixings and expert
// action kinds given, evaluated as above; sorted eligible first, then by
// distance: the front is the calibrated choice.
std::vector<ReacherCalibrationPoint> calibrate_reacher_demos(const env::Reacher& env, const algo::SacActor& red,
                                                             const algo::SacActor& yellow,
                                                             const std::vector<std::pair<double, double>>& schedules,
                                                             std::uint64_t seed, int pairs);

std::string to_string(ReacherMixing m);  // "per-step" | "per-trajectory"

// docs/data.md's Reacher rule for one layout (its experts given).
// Cross-mode dominance: 100 demonstrations of each expert alone (p = 1, per
// step, sampled actions, seed 0); the share of (red, yellow) pairs in which
// one Pareto-dominates the other, each way. The grid: one shared p in
// {0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95} x mixing x the expert's sampled or
// mean action, 5 (training, withheld) pairs from seeds (1000, 1001), ...,
// sorted by docs/data.md's distance, then the spread of the average, then
// the grid's order.
struct PaperLikeReacherLayout {
  double red_dominates_yellow = 0, yellow_dominates_red = 0;  // shares of the 100 x 100 pairs
  bool eligible() const { return red_dominates_yellow == 0 && yellow_dominates_red == 0; }
  std::vector<ReacherCalibrationPoint> grid;  // sorted; ReacherCalibrationPoint::distance is docs/data.md's d
};
PaperLikeReacherLayout paper_like_reacher_layout(const env::Reacher& env, const algo::SacActor& red, const algo::SacActor& yellow);
// docs/data.md's distance d of a Demonstrations row to the paper's:
// max(|min - 0| / .05, |avg - .144| / .05, |max - .333| / .06)
double paper_row_distance(const DemonstrationStatistics& s);
// The seeds of the shipped paper-like sets (docs/data.md)
inline constexpr std::uint64_t kReacherTrainingSeed = 7;
inline constexpr std::uint64_t kReacherWithheldSeed = 8;
// docs/data.md's paper-like set for a layout's experts, written into dir:
// the layout check and grid (calibration.csv), the rule's choice replicated
// over 5 pairs with seeds (2000, 2001), ..., (2008, 2009) (replication.csv),
// and the demonstrations (training seed 7, withheld 8). InvalidArgument when
// the layout is not eligible.
struct PaperLikeReacherReport {
  PaperLikeReacherLayout layout;
  ReacherCalibrationPoint chosen;
  std::vector<ReacherCalibrationPoint> replications;  // distance: d of each pair
  double replicated_distance = 0;                     // their mean
  std::vector<std::string> files;
};
PaperLikeReacherReport write_paper_like_reacher(const env::Reacher& env, const algo::SacActor& red, const algo::SacActor& yellow,
                                                const std::string& dir);
// paper_like_calibration.csv of a layout: the cross-mode shares, then one row per grid point
std::string paper_like_reacher_csv(const PaperLikeReacherLayout& layout);

// calibration.csv: one row per grid point
std::string calibration_csv(const std::vector<ReacherCalibrationPoint>& points);

// The grid of psd generate reacher --calibrate: (p_max, p_min) schedules.
std::vector<std::pair<double, double>> reacher_calibration_schedules();

// `psd generate reacher` (the registry entry's generate): one SAC expert per
// target trained into options.out (or read from options.experts_dir), their
// final distances, and the scheduled demonstrations (seed, withheld seed + 1);
// options.calibrate adds the generator's grid (calibration.csv); with
// options.paper_like (needs options.layout) the experts, checks and
// write_paper_like_reacher's set go to out/paper_like instead.
GenerateReport generate_reacher_data(const GenerateOptions& options);

}  // namespace psd::experiments
