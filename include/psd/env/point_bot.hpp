#pragma once
// Point Bot (PG-BROIL, Javed et al. 2021; Section 4.3): a point mass in the
// plane with state (x, vx, y, vy), force action (fx, fy) clipped to
// [-max_force, max_force], mass 1 and air resistance:
//   x' = x + vx,  vx' = (1 - air_resistance) vx + fx + noise,  (same for y)
// starting near `start`; the episode ends within goal_threshold of the goal
// (when end_at_goal) or after `horizon` steps. Cost features per
// trajectory: steps in gray (inside an obstacle), steps in white, and the
// sum over steps of the distance to the goal (PointBotSpec says which state
// of a step counts, and the readings where PG-BROIL's code and ours differ).
#include <array>
#include <vector>

#include "psd/core/rng.hpp"
#include "psd/env/environment.hpp"

namespace psd::env {

struct Rect {
  double x0, x1, y0, y1;
  bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// Point Bot's id: its name, its registry entry's, data/<id>/ and results/<id>/.
inline constexpr const char* kPointBotName = "pointbot";

struct PointBotSpec {
  double start_x = -170, start_y = -130;  // start position (velocity zero)
  double start_jitter = 1.0;              // the start's spread: the Gaussian's std, or (uniform start) the +- range
  double goal_x = 0, goal_y = 0;
  double goal_threshold = 10;             // the PSD paper's value (PG-BROIL: 1)
  double max_force = 1;
  double air_resistance = 0.2;
  double noise = 0.05;                    // std of the Gaussian added to each velocity component
  int horizon = 100;
  // false: every episode runs `horizon` steps, as in PG-BROIL's code (docs/readings.md, `episode`)
  bool end_at_goal = true;
  // Where PG-BROIL's Point Bot (its spinup/envs/pointbot.py) and ours could
  // differ, each a reading of docs/readings.md (the headline first):
  // the goal test on the whole state, |(x, vx, y, vy) - (goal, 0, goal, 0)| <= goal_threshold
  // (PG-BROIL's is_stable; the demonstrator saves a demonstration only then), or on the position alone
  bool goal_on_state = true;
  // the start drawn from N(start, start_jitter^2) in all four components (PG-BROIL's reset: velocities too),
  // or uniform within +-start_jitter of the start position, at rest
  bool gaussian_start = true;
  // the noise on the velocities only (the paper: "noisy, velocity-based air resistance"), or on all four
  // components (PG-BROIL's _next_state)
  bool noise_on_positions = false;
  // each step's features count the state it starts from, white starting at 1 (PG-BROIL's augment_feature
  // with feature = [0, 1]), or the state it ends in, from 0
  bool pre_step_features = true;
  // two gray obstacles on the straight line from start to goal (docs/pointbot.md)
  std::vector<Rect> obstacles{{-130, -90, -115, -60}, {-60, -20, -55, -10}};
  // observation = state / observation_scale (keeps tanh units out of saturation)
  double observation_scale = 100;
};

class PointBot : public Environment {
 public:
  explicit PointBot(PointBotSpec spec = {});
  const PointBotSpec& spec() const { return spec_; }

  std::string name() const override { return kPointBotName; }
  int observation_size() const override { return 4; }
  int action_size() const override { return 2; }
  int max_steps() const override { return spec_.horizon; }
  std::vector<std::string> feature_names() const override { return {"gray_steps", "white_steps", "goal_distance"}; }
  std::unique_ptr<EnvState> new_state() const override;
  void reset(EnvState& state, std::uint64_t seed, float* observation) const override;
  StepOutcome step(EnvState& state, const float* action, float* observation, double* features) const override;
  bool position(const EnvState& state, double* xy) const override;

  bool in_obstacle(double x, double y) const;

 private:
  void observe(const EnvState& state, float* observation) const;
  PointBotSpec spec_;
};

struct PointBotState : EnvState {
  std::array<double, 4> s{};  // x, vx, y, vy
  Rng rng{0};
};

}  // namespace psd::env
