#pragma once
// The Reacher experts and demonstrations (data/reacher/): one SAC expert per
// target, and 15 demonstrations per target mixing the expert's action (with
// probability p) with a uniformly random one (1 - p), p spread over the 15.
// Requires libtorch and MuJoCo.
#include <cstdint>
#include <string>
#include <vector>

#include "psd/algo/common/rollout.hpp"
#include "psd/env/reacher.hpp"
#include "psd/learn/sac.hpp"

namespace psd::experiments {

inline constexpr int kReacherExpertHidden = 256;
// The expert's share of the actions, spread linearly over the 15
// demonstrations of a target (docs/reacher.md explains the range).
inline constexpr double kReacherExpertProbabilityMax = 0.8, kReacherExpertProbabilityMin = 0.2;

struct ReacherDemos {
  std::vector<algo::Trajectory> trajectories;
  std::vector<std::string> ids, labels;  // label: red | yellow
  std::vector<double> expert_probability;
};

// SAC on the reward -(distance to the target) - ||a||^2; target 0 red, 1 yellow.
learn::SacResult train_reacher_expert(const env::Reacher& env, int target, std::uint64_t seed, int steps,
                                      const std::function<void(const learn::SacProgress&)>& on_progress = {});

// Final fingertip distance to the target over `episodes` deterministic episodes.
std::vector<double> expert_final_distances(const env::Reacher& env, const learn::SacActor& actor, int target, int episodes,
                                           std::uint64_t seed);

// 15 demonstrations per target; demonstration i of a target uses
// p_i = max - (max - min) i / 14 with the constants above.
ReacherDemos make_reacher_demos(const env::Reacher& env, const learn::SacActor& red, const learn::SacActor& yellow,
                                std::uint64_t seed);

void write_reacher_demos(const ReacherDemos& demos, const env::Reacher& env, const std::string& dir);
ReacherDemos read_reacher_demos(const env::Reacher& env, const std::string& dir);

}  // namespace psd::experiments
