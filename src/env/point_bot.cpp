#include "psd/env/point_bot.hpp"

#include <algorithm>
#include <cmath>

#include "psd/core/error.hpp"

namespace psd::env {

PointBot::PointBot(PointBotSpec spec) : spec_(std::move(spec)) {
  if (spec_.horizon < 1) throw InvalidArgument("PointBot: horizon must be >= 1");
  if (!(spec_.max_force > 0) || !(spec_.goal_threshold > 0) || spec_.noise < 0 || !(spec_.observation_scale > 0))
    throw InvalidArgument("PointBot: max_force, goal_threshold and observation_scale must be > 0, noise >= 0");
  if (spec_.air_resistance < 0 || spec_.air_resistance >= 1) throw InvalidArgument("PointBot: air_resistance must be in [0, 1)");
}

std::unique_ptr<EnvState> PointBot::new_state() const { return std::make_unique<PointBotState>(); }

bool PointBot::in_obstacle(double x, double y) const {
  return std::any_of(spec_.obstacles.begin(), spec_.obstacles.end(), [&](const Rect& r) { return r.contains(x, y); });
}

void PointBot::observe(const EnvState& state, float* observation) const {
  const auto& s = static_cast<const PointBotState&>(state).s;
  for (int i = 0; i < 4; ++i) observation[i] = static_cast<float>(s[i] / spec_.observation_scale);
}

void PointBot::reset(EnvState& state, std::uint64_t seed, float* observation) const {
  auto& st = static_cast<PointBotState&>(state);
  st.rng = Rng(seed);
  st.t = 0;
  if (spec_.gaussian_start) {
    const double x = st.rng.normal(), vx = st.rng.normal(), y = st.rng.normal(), vy = st.rng.normal();
    st.s = {spec_.start_x + spec_.start_jitter * x, spec_.start_jitter * vx, spec_.start_y + spec_.start_jitter * y,
            spec_.start_jitter * vy};
  } else {
    st.s = {spec_.start_x + spec_.start_jitter * (2 * st.rng.uniform() - 1), 0.0,
            spec_.start_y + spec_.start_jitter * (2 * st.rng.uniform() - 1), 0.0};
  }
  observe(st, observation);
}

StepOutcome PointBot::step(EnvState& state, const float* action, float* observation, double* features) const {
  auto& st = static_cast<PointBotState&>(state);
  auto& s = st.s;
  const double fx = std::clamp(static_cast<double>(action[0]), -spec_.max_force, spec_.max_force);
  const double fy = std::clamp(static_cast<double>(action[1]), -spec_.max_force, spec_.max_force);
  const double keep = 1.0 - spec_.air_resistance;
  // one step's features: the state it starts from (pre_step_features), or the one it ends in
  const auto count = [&](double px, double py) {
    const bool gray = in_obstacle(px, py);
    features[0] += gray ? 1.0 : 0.0;
    features[1] += gray ? 0.0 : 1.0;
    features[2] += std::hypot(px - spec_.goal_x, py - spec_.goal_y);
  };
  if (spec_.pre_step_features) {
    if (st.t == 0) features[1] += 1.0;  // PG-BROIL's white count starts at 1
    count(s[0], s[2]);
  }
  // s' = A s + B a + noise: positions move by the old velocities
  double x = s[0] + s[1], y = s[2] + s[3];
  if (spec_.noise_on_positions) {
    x += spec_.noise * st.rng.normal();
    y += spec_.noise * st.rng.normal();
  }
  const double vx = keep * s[1] + fx + spec_.noise * st.rng.normal();
  const double vy = keep * s[3] + fy + spec_.noise * st.rng.normal();
  s = {x, vx, y, vy};
  ++st.t;
  if (!spec_.pre_step_features) count(x, y);
  observe(st, observation);
  StepOutcome out;
  const double dx = x - spec_.goal_x, dy = y - spec_.goal_y;
  const double distance = spec_.goal_on_state ? std::sqrt(dx * dx + vx * vx + dy * dy + vy * vy) : std::hypot(dx, dy);
  out.terminated = spec_.end_at_goal && distance <= spec_.goal_threshold;
  out.truncated = !out.terminated && st.t >= spec_.horizon;
  return out;
}

bool PointBot::position(const EnvState& state, double* xy) const {
  const auto& s = static_cast<const PointBotState&>(state).s;
  xy[0] = s[0];
  xy[1] = s[2];
  return true;
}

}  // namespace psd::env
