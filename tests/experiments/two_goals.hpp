#pragma once
// The worked example of docs/environments.md: a two-goal line, its
// demonstrations and its registry entry, registered by the tests alone
// (registry_test.cpp runs it through psd reproduce's call; learners_test.cpp
// adds learners to its experiment).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"
#include "psd/env/trajectory.hpp"
#include "psd/experiments/registry.hpp"

namespace psd::experiments::examples {

// docs/environments.md, step 1: the environment. x starts at 0 on [-1, 1];
// an action moves it by 0.1 a; the features are the distances to the goals
// at -1 and +1, summed over 20 steps (costs).
class TwoGoals : public env::Environment {
 public:
  struct State : env::EnvState {
    double x = 0;
  };
  explicit TwoGoals(double speed = 0.1) : speed_(speed) {}
  std::string name() const override { return "two_goals"; }
  int observation_size() const override { return 1; }
  int action_size() const override { return 1; }
  int max_steps() const override { return 20; }
  std::vector<std::string> feature_names() const override { return {"left_distance", "right_distance"}; }
  std::unique_ptr<env::EnvState> new_state() const override { return std::make_unique<State>(); }
  void reset(env::EnvState& s, std::uint64_t seed, float* obs) const override {
    auto& st = static_cast<State&>(s);
    st.x = 0.05 * (Rng(seed).uniform() - 0.5);
    st.t = 0;
    obs[0] = static_cast<float>(st.x);
  }
  env::StepOutcome step(env::EnvState& s, const float* a, float* obs, double* f) const override {
    auto& st = static_cast<State&>(s);
    st.x = std::clamp(st.x + speed_ * std::clamp(static_cast<double>(a[0]), -1.0, 1.0), -1.0, 1.0);
    ++st.t;
    f[0] += std::abs(st.x + 1);
    f[1] += std::abs(st.x - 1);
    obs[0] = static_cast<float>(st.x);
    return {false, st.t >= 20};
  }

 private:
  double speed_;
};

// step 2: its demonstrations, five to each goal at a speed drawn per demonstration
inline Demonstrations two_goal_demos(const env::Environment& env, std::uint64_t seed) {
  Demonstrations d;
  Rng rng(seed);
  for (int i = 0; i < 10; ++i) {
    const float push = static_cast<float>((i < 5 ? -1.0 : 1.0) * (0.4 + 0.6 * rng.uniform()));
    d.trajectories.push_back(env::rollout(env, rng.next_u64(), [push](const float*, float* a) { a[0] = push; }));
    d.labels.push_back(i < 5 ? "left" : "right");
    d.ids.push_back(std::to_string(i));
  }
  return d;
}

// step 3: its entry, registered once
inline EnvironmentEntry two_goals_entry() {
  static const TwoGoals env;
  EnvironmentEntry e;
  e.id = "two_goals";
  e.title = "Two goals";
  e.help = "A line with a goal at each end";
  e.make = [](const nlohmann::json& options) -> std::unique_ptr<env::Environment> {
    double speed = 0.1;
    for (const auto& [key, value] : options.items()) {
      if (key != "speed" || !value.is_number()) throw InvalidArgument("two_goals: unknown option " + key + " (speed)");
      speed = value.get<double>();
    }
    return std::make_unique<TwoGoals>(speed);
  };
  e.defaults = [] {
    PolicyExperimentOptions o;
    o.out_dir = "results/two_goals";
    o.iterations = 50;
    o.alpha_iterations = 50;
    o.gail_iterations = 10;
    o.learning_rate = 1e-3;
    o.rollouts = 20;
    o.eval_rollouts = 100;
    o.num_weights = 100;
    return o;
  };
  e.experiment = [](const PolicyExperimentOptions&) {
    PolicyExperiment x;
    x.title = "Two goals";
    x.variant = "scripted";
    x.env = &env;
    x.demos = two_goal_demos(env, 1);
    x.withheld = two_goal_demos(env, 2);
    x.quick = QuickBudget{4, 2, 50, 20, 20};
    x.table_stem = "two_goals";
    x.share_column = "left_fraction";
    x.share_label = "left-goal rollouts";
    x.share_name = "left-goal share";
    x.share = [](const std::vector<env::Trajectory>& t) {
      double left = 0;
      for (const auto& r : t) left += r.features[0] < r.features[1] ? 1.0 : 0.0;
      return left / static_cast<double>(t.size());
    };
    return x;
  };
  return e;
}


}  // namespace psd::experiments::examples
