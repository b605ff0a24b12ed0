#pragma once
// One-dimensional toy tasks for the learner tests.
#include <algorithm>
#include <cmath>

#include "psd/core/rng.hpp"
#include "psd/env/environment.hpp"

namespace psd::test {

// Observation t / horizon, one action, `horizon` steps; the single feature sums the actions.
class LineEnv : public env::Environment {
 public:
  explicit LineEnv(int horizon = 5) : horizon_(horizon) {}
  std::string name() const override { return "line"; }
  int observation_size() const override { return 1; }
  int action_size() const override { return 1; }
  int max_steps() const override { return horizon_; }
  std::vector<std::string> feature_names() const override { return {"action_sum"}; }
  std::unique_ptr<env::EnvState> new_state() const override { return std::make_unique<env::EnvState>(); }
  void reset(env::EnvState& s, std::uint64_t, float* obs) const override {
    s.t = 0;
    obs[0] = 0;
  }
  env::StepOutcome step(env::EnvState& s, const float* action, float* obs, double* features) const override {
    features[0] += action[0];
    ++s.t;
    obs[0] = static_cast<float>(s.t) / static_cast<float>(horizon_);
    return {false, s.t >= horizon_};
  }

 private:
  int horizon_;
};

// x in [-1, 1] starts near -0.5; an action moves it by 0.2 a; the single
// feature sums |x - 0.5| over 20 steps.
class ReachHalf : public env::Environment {
 public:
  struct State : env::EnvState {
    double x = 0;
  };
  std::string name() const override { return "reach_half"; }
  int observation_size() const override { return 1; }
  int action_size() const override { return 1; }
  int max_steps() const override { return 20; }
  std::vector<std::string> feature_names() const override { return {"distance"}; }
  std::unique_ptr<env::EnvState> new_state() const override { return std::make_unique<State>(); }
  void reset(env::EnvState& s, std::uint64_t seed, float* obs) const override {
    auto& st = static_cast<State&>(s);
    Rng rng(seed);
    st.x = -0.5 + 0.2 * (rng.uniform() - 0.5);
    st.t = 0;
    obs[0] = static_cast<float>(st.x);
  }
  env::StepOutcome step(env::EnvState& s, const float* a, float* obs, double* f) const override {
    auto& st = static_cast<State&>(s);
    st.x = std::clamp(st.x + 0.2 * std::clamp(static_cast<double>(a[0]), -1.0, 1.0), -1.0, 1.0);
    ++st.t;
    f[0] += std::abs(st.x - 0.5);
    obs[0] = static_cast<float>(st.x);
    return {false, st.t >= 20};
  }
};

}  // namespace psd::test
