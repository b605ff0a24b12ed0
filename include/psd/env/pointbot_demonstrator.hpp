#pragma once
// A scripted, noisy Point Bot demonstrator standing in for the paper's human
// demonstrations (which are not public): it follows waypoints with a
// velocity controller. Routes: "avoid" (around both obstacles), "straight"
// (through both), "avoid-first" and "avoid-second" (the mixed ones).
#include <cstdint>
#include <string>
#include <vector>

#include "psd/env/trajectory.hpp"
#include "psd/env/point_bot.hpp"

namespace psd::env {

struct DemonstratorOptions {
  double waypoint_jitter = 5;  // uniform +- shift of each intermediate waypoint
  double action_noise = 0.1;   // std of Gaussian noise on each force component
  double speed = 4.0;          // cruising speed (terminal speed is max_force / air_resistance = 5)
};

struct Demonstration {
  std::string route;  // avoid | straight | avoid-first | avoid-second
  std::string label;  // mode label: "avoid" or "oblivious"
  env::Trajectory trajectory;
};

// One demonstration along `route`; seed drives the jitter, the action noise
// and the environment's noise.
Demonstration demonstrate(const PointBot& env, const std::string& route, std::uint64_t seed,
                          const DemonstratorOptions& options = {});

// The shipped set: 10 demonstrations, 5 per mode (avoid: 4 x avoid + 1 x
// avoid-first; oblivious: 4 x straight + 1 x avoid-second); `noisy` uses
// jitter 15 and action noise 0.35 (Figure 12).
std::vector<Demonstration> pointbot_demonstrations(const PointBot& env, std::uint64_t seed, bool noisy);
// The same routes with the demonstrator's options given.
std::vector<Demonstration> pointbot_demonstrations(const PointBot& env, std::uint64_t seed, const DemonstratorOptions& options);

}  // namespace psd::env
