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

// A demonstrator like the paper's (PG-BROIL's `demonstrations/demonstrator.py`,
// docs/data.md): each step is one click, whose force is the tool's (max_force
// on the axis of the larger distance to the clicked point, the proportional
// share on the other); the clicks follow a waypoint plan with Gaussian click
// noise; within settle_radius of the goal it settles with the tool's `g` key
// (a tenth of the force, towards the goal); a demonstration is kept only once
// the environment reports the goal reached, and drawn again otherwise.
struct ClickDemonstratorOptions {
  double waypoint_spread = 10;  // std of the Gaussian shift of each intermediate waypoint, per demonstration
  int partial_avoiders = 1;     // of the 5 `avoid` demonstrations, how many go around one box only (0..5)
  double click_noise = 5;       // std of the Gaussian offset of each click, per coordinate
  double waypoint_radius = 12;  // the next waypoint once within this distance of the current one
  double settle_radius = 30;    // the `g` key within this distance of the goal
  int max_redraws = 50;         // InvalidArgument when a demonstration has not reached the goal after this many draws
  void validate() const;        // InvalidArgument naming the field
};

// One click demonstration along `plan`: "both" (around both boxes), "first"
// (around the first, through the second), "second" (through the first,
// around the second) or "straight" (through both). redraws: how many draws
// did not reach the goal before this one.
Demonstration click_demonstrate(const PointBot& env, const std::string& plan, std::uint64_t seed,
                                const ClickDemonstratorOptions& options, int* redraws = nullptr);

// Ten click demonstrations, two labelled modes of 5 (docs/data.md): `avoid`
// (5 - partial_avoiders around both boxes, then the partial ones around the
// first and the second box alternately) and `oblivious` (5 straight). Needs
// a goal-terminated environment (end_at_goal). redraws: their sum.
std::vector<Demonstration> click_demonstrations(const PointBot& env, std::uint64_t seed, const ClickDemonstratorOptions& options,
                                                int* redraws = nullptr);

}  // namespace psd::env
