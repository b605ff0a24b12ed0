#pragma once
// The Point Bot demonstrations of `psd reproduce pointbot` (data/pointbot/).
#include <cstdint>
#include <string>
#include <vector>

#include "psd/algo/common/rollout.hpp"
#include "psd/env/point_bot.hpp"

namespace psd::experiments {

struct PointBotDemos {
  std::vector<algo::Trajectory> trajectories;
  std::vector<std::string> ids, labels;  // id: route name and index; label: avoid | oblivious
};

// The scripted demonstrations (env::pointbot_demonstrations) for a seed.
PointBotDemos make_pointbot_demos(const env::PointBot& bot, std::uint64_t seed, bool noisy);

// <dir>/<stem>.csv: id,label,gray_steps,white_steps,goal_distance; and
// <dir>/<stem>_steps.csv: demo,t,x,vx,y,vy,fx,fy (state before the action).
void write_pointbot_demos(const PointBotDemos& demos, const env::PointBot& bot, const std::string& dir,
                          const std::string& stem);
PointBotDemos read_pointbot_demos(const env::PointBot& bot, const std::string& dir, const std::string& stem);

}  // namespace psd::experiments
