#pragma once
// A one-dimensional toy task for the learner tests: observation t / horizon,
// one action, `horizon` steps; the single feature sums the actions.
#include "psd/env/environment.hpp"

namespace psd::test {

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

}  // namespace psd::test
