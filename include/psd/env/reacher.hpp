#pragma once
// A two-target Reacher on MuJoCo (Section 4.3): Gymnasium's planar two-link
// arm (timestep 0.01, RK4, 2 physics steps per action, armature and damping
// 1, second joint limited to +-3 rad, motors with gear 200 and control range
// +-1, links 0.1 and 0.11, no contacts, 50 actions per episode), written as
// our own MJCF and loaded from memory through MuJoCo's virtual file system,
// with two fixed targets, red and yellow (docs/reacher.md).
// Observation (10): cos q0, cos q1, sin q0, sin q1, dq0, dq1, fingertip - red
// (x, y), fingertip - yellow (x, y). Cost features: the sum over steps of the
// fingertip's distance to the red and to the yellow target. The model sizes
// MuJoCo's arena for what it needs (no contacts, 2 joints): an mjData takes
// 0.17 MB instead of the 10 MB of MuJoCo 2.2's default. This header does not
// include MuJoCo.
#include <array>
#include <memory>
#include <string>

#include "psd/env/environment.hpp"

namespace psd::env {

struct ReacherSpec {
  // target positions (x, y): radius 0.15 at 60 and 120 degrees, chosen by the
  // demonstration calibration of docs/reacher.md
  std::array<double, 2> red{0.075, 0.130};
  std::array<double, 2> yellow{-0.075, 0.130};
  int episode_steps = 50;
  double init_angle_noise = 0.1;   // qpos ~ U(-0.1, 0.1) (Gymnasium)
  double init_velocity_noise = 0.005;  // qvel ~ U(-0.005, 0.005)
};

// Targets placed symmetrically about the arm's start direction (the fingertip
// starts near (0.21, 0)): red at +angle_degrees, yellow at -angle_degrees, at
// `radius` from the base (docs/data.md's layouts); the rest as ReacherSpec's defaults.
ReacherSpec symmetric_reacher_layout(double angle_degrees, double radius = 0.15);

// The Reacher's id: its name, its registry entry's, data/<id>/ and results/<id>/.
inline constexpr const char* kReacherName = "reacher";

class Reacher : public Environment {
 public:
  explicit Reacher(ReacherSpec spec = {});
  ~Reacher() override;
  Reacher(const Reacher&) = delete;
  Reacher& operator=(const Reacher&) = delete;

  const ReacherSpec& spec() const { return spec_; }
  std::string name() const override { return kReacherName; }
  int observation_size() const override { return 10; }
  int action_size() const override { return 2; }
  int max_steps() const override { return spec_.episode_steps; }
  std::vector<std::string> feature_names() const override { return {"red_distance", "yellow_distance"}; }
  std::unique_ptr<EnvState> new_state() const override;
  void reset(EnvState& state, std::uint64_t seed, float* observation) const override;
  StepOutcome step(EnvState& state, const float* action, float* observation, double* features) const override;
  // the fingertip position (x, y)
  bool position(const EnvState& state, double* xy) const override;

  // For tests and figures: set the joint angles and velocities directly.
  void set_joints(EnvState& state, double q0, double q1, double dq0, double dq1) const;
  void joints(const EnvState& state, double* q) const;  // q0, q1, dq0, dq1
  // The MJCF text the model is compiled from.
  static std::string mjcf(const ReacherSpec& spec);

 private:
  struct Model;
  ReacherSpec spec_;
  std::unique_ptr<Model> model_;
};

}  // namespace psd::env
