#pragma once
// The Reacher experts and demonstrations (data/reacher/): one SAC expert per
// target, and 15 demonstrations per target mixing the expert's action (with
// probability p) with a uniformly random one (1 - p), p spread over the 15.
// Requires MuJoCo.
#include <cstdint>
#include <string>
#include <vector>

#include "psd/algo/sac.hpp"
#include "psd/env/reacher.hpp"
#include "psd/experiments/demonstrations.hpp"

namespace psd::experiments {

inline constexpr int kReacherExpertHidden = 256;
// The expert's share of the actions, spread linearly over the 15
// demonstrations of a target (docs/reacher.md explains the range).
inline constexpr double kReacherExpertProbabilityMax = 0.8, kReacherExpertProbabilityMin = 0.2;

// SAC on the reward -(distance to the target) - ||a||^2; target 0 red, 1 yellow.
algo::SacResult train_reacher_expert(const env::Reacher& env, int target, std::uint64_t seed, int steps,
                                      const std::function<void(const algo::SacProgress&)>& on_progress = {});

// Final fingertip distance to the target over `episodes` deterministic episodes.
std::vector<double> expert_final_distances(const env::Reacher& env, const algo::SacActor& actor, int target, int episodes,
                                           std::uint64_t seed);

// 15 demonstrations per target (labels red | yellow, ids <label>-<i>);
// demonstration i of a target uses p_i = max - (max - min) i / 14 with the
// constants above. Stored with write_demonstrations().
Demonstrations make_reacher_demos(const env::Reacher& env, const algo::SacActor& red, const algo::SacActor& yellow,
                                std::uint64_t seed);

}  // namespace psd::experiments
