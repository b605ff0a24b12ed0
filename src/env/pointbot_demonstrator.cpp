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

void ClickDemonstratorOptions::validate() const {
  if (!(waypoint_spread >= 0) || !(click_noise >= 0)) throw InvalidArgument("ClickDemonstratorOptions: spread and click noise must be >= 0");
  if (partial_avoiders < 0 || partial_avoiders > 5) throw InvalidArgument("ClickDemonstratorOptions.partial_avoiders must be in 0..5");
  if (!(waypoint_radius > 0) || !(settle_radius > 0)) throw InvalidArgument("ClickDemonstratorOptions: radii must be > 0");
  if (max_redraws < 0) throw InvalidArgument("ClickDemonstratorOptions.max_redraws must be >= 0");
}

namespace {

// the intermediate waypoints of a click plan (docs/data.md; the goal is appended)
std::vector<Point> click_plan(const std::string& plan) {
  if (plan == "both") return {{-80, -130}, {-10, -65}};      // below and right of each box
  if (plan == "first") return {{-80, -130}, {-40, -32.5}};   // around the first, through the second's middle
  if (plan == "second") return {{-110, -87.5}, {-10, -65}};  // through the first's middle, around the second
  if (plan == "straight") return {{-85, -65}};               // the straight line's middle
  throw InvalidArgument("unknown click plan '" + plan + "' (both, first, second, straight)");
}

// the demonstrator tool's force towards (dx, dy): `force` on the axis of the
// larger distance, the proportional share on the other
void click_force(double dx, double dy, double force, float* action) {
  const double ax = std::abs(dx), ay = std::abs(dy);
  if (ax == 0 && ay == 0) {
    action[0] = action[1] = 0;
    return;
  }
  const double fx = ax >= ay ? force : force * ax / ay, fy = ax >= ay ? force * ay / ax : force;
  action[0] = static_cast<float>(dx >= 0 ? fx : -fx);
  action[1] = static_cast<float>(dy >= 0 ? fy : -fy);
}

}  // namespace

Demonstration click_demonstrate(const PointBot& env, const std::string& plan, std::uint64_t seed,
                                const ClickDemonstratorOptions& options, int* redraws) {
  options.validate();
  if (!env.spec().end_at_goal)
    throw InvalidArgument("the click demonstrator keeps a demonstration once it reaches the goal: it needs end_at_goal");
  const std::vector<Point> planned = click_plan(plan);
  const double scale = env.spec().observation_scale, max_force = env.spec().max_force;
  const Point goal{env.spec().goal_x, env.spec().goal_y};
  for (int draw = 0; draw <= options.max_redraws; ++draw) {
    const std::uint64_t s = Rng::child(seed, static_cast<std::uint64_t>(draw)).next_u64();
    Rng rng = Rng::child(s, 1);
    std::vector<Point> waypoints = planned;
    for (auto& w : waypoints) {
      w.x += options.waypoint_spread * rng.normal();
      w.y += options.waypoint_spread * rng.normal();
    }
    waypoints.push_back(goal);
    std::size_t target = 0;
    auto act = [&](const float* obs, float* action) {
      const double x = obs[0] * scale, y = obs[2] * scale;
      if (std::hypot(goal.x - x, goal.y - y) < options.settle_radius) {
        // the `g` key: a tenth of the force towards the goal (the tool gives x a fifth when the goal is
        // below and left and x is the larger distance)
        const double dx = goal.x - x, dy = goal.y - y;
        click_force(dx, dy, max_force / 10, action);
        if (dx < 0 && dy < 0 && std::abs(dx) >= std::abs(dy)) action[0] = static_cast<float>(-max_force / 5);
        return;
      }
      while (target + 1 < waypoints.size() && std::hypot(waypoints[target].x - x, waypoints[target].y - y) < options.waypoint_radius)
        ++target;
      const double cx = waypoints[target].x + options.click_noise * rng.normal();
      const double cy = waypoints[target].y + options.click_noise * rng.normal();
      click_force(cx - x, cy - y, max_force, action);
    };
    Demonstration demo{plan, plan == "straight" ? "oblivious" : "avoid", {}};
    demo.trajectory = env::rollout(env, Rng::child(s, 2).next_u64(), act);
    if (demo.trajectory.terminated) {
      if (redraws) *redraws += draw;
      return demo;
    }
  }
  throw InvalidArgument("click demonstrator: plan " + plan + " did not reach the goal in " + std::to_string(options.max_redraws + 1) +
                        " draws");
}

std::vector<Demonstration> click_demonstrations(const PointBot& env, std::uint64_t seed, const ClickDemonstratorOptions& options,
                                                int* redraws) {
  std::vector<std::string> plans;
  for (int i = 0; i < 5 - options.partial_avoiders; ++i) plans.push_back("both");
  for (int i = 0; i < options.partial_avoiders; ++i) plans.push_back(i % 2 == 0 ? "first" : "second");
  for (int i = 0; i < 5; ++i) plans.push_back("straight");
  std::vector<Demonstration> out;
  for (std::size_t i = 0; i < plans.size(); ++i)
    out.push_back(click_demonstrate(env, plans[i], Rng::child(seed, 300 + i).next_u64(), options, redraws));
  return out;
}

}  // namespace psd::env
