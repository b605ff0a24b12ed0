#include "psd/env/pointbot_demonstrator.hpp"

#include <algorithm>
#include <cmath>

#include "psd/core/error.hpp"

namespace psd::env {

namespace {

struct Point {
  double x, y;
};

// intermediate waypoints of each route (the goal is appended)
std::vector<Point> route_waypoints(const std::string& route) {
  if (route == "straight") return {};
  if (route == "avoid") return {{-80, -130}, {-10, -65}};
  if (route == "avoid-first") return {{-80, -130}};
  if (route == "avoid-second") return {{-50, -90}, {-10, -60}};
  throw InvalidArgument("unknown Point Bot route '" + route + "' (avoid, straight, avoid-first, avoid-second)");
}

}  // namespace

Demonstration demonstrate(const PointBot& env, const std::string& route, std::uint64_t seed,
                          const DemonstratorOptions& options) {
  Rng rng = Rng::child(seed, 1);
  std::vector<Point> waypoints = route_waypoints(route);
  for (auto& w : waypoints) {
    w.x += options.waypoint_jitter * (2 * rng.uniform() - 1);
    w.y += options.waypoint_jitter * (2 * rng.uniform() - 1);
  }
  waypoints.push_back({env.spec().goal_x, env.spec().goal_y});
  std::size_t target = 0;
  const double scale = env.spec().observation_scale, max_force = env.spec().max_force;
  auto act = [&](const float* obs, float* action) {
    const double x = obs[0] * scale, vx = obs[1] * scale, y = obs[2] * scale, vy = obs[3] * scale;
    while (target + 1 < waypoints.size() && std::hypot(waypoints[target].x - x, waypoints[target].y - y) < 12) ++target;
    const double dx = waypoints[target].x - x, dy = waypoints[target].y - y, d = std::hypot(dx, dy);
    // slow down near the goal, cruise elsewhere; without goal termination
    // the wanted speed falls to zero at the goal, so the point mass settles there
    const double floor = env.spec().end_at_goal ? 0.5 : 0.0;
    const double speed = target + 1 == waypoints.size() ? std::min(options.speed, 0.25 * d + floor) : options.speed;
    const double wx = d > 0 ? speed * dx / d : 0, wy = d > 0 ? speed * dy / d : 0;
    const double keep = 1 - env.spec().air_resistance;
    action[0] = static_cast<float>(std::clamp(wx - keep * vx + options.action_noise * rng.normal(), -max_force, max_force));
    action[1] = static_cast<float>(std::clamp(wy - keep * vy + options.action_noise * rng.normal(), -max_force, max_force));
  };
  Demonstration demo{route, route == "avoid" || route == "avoid-first" ? "avoid" : "oblivious", {}};
  demo.trajectory = env::rollout(env, Rng::child(seed, 2).next_u64(), act);
  return demo;
}

std::vector<Demonstration> pointbot_demonstrations(const PointBot& env, std::uint64_t seed, bool noisy) {
  DemonstratorOptions o;
  if (noisy) {
    o.waypoint_jitter = 15;
    o.action_noise = 0.35;
  }
  return pointbot_demonstrations(env, seed, o);
}

std::vector<Demonstration> pointbot_demonstrations(const PointBot& env, std::uint64_t seed, const DemonstratorOptions& o) {
  const std::vector<std::string> routes{"avoid",    "avoid",    "avoid",    "avoid",    "avoid-first",
                                        "straight", "straight", "straight", "straight", "avoid-second"};
  std::vector<Demonstration> out;
  for (std::size_t i = 0; i < routes.size(); ++i) out.push_back(demonstrate(env, routes[i], Rng::child(seed, 100 + i).next_u64(), o));
  return out;
}

}  // namespace psd::env
