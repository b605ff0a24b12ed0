// The environment registry, and the worked example of docs/environments.md:
// a two-goal line registered by this test alone, its experiment run by the
// call psd reproduce makes.
#include "psd/experiments/registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"
#include "psd/env/trajectory.hpp"
#include "psd/experiments/builtin_environments.hpp"
#include "psd/experiments/run_config.hpp"
#include "test_util.hpp"

namespace psd::experiments {

namespace {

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
Demonstrations two_goal_demos(const env::Environment& env, std::uint64_t seed) {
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
EnvironmentEntry two_goals_entry() {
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

}  // namespace

TEST(Registry, TheBuiltInEnvironmentsAreThereByTheirIds) {
  register_builtin_environments();
  register_builtin_environments();  // once only
  const std::vector<std::string> ids = environment_ids();
  ASSERT_FALSE(ids.empty());
  EXPECT_EQ(ids.front(), "pointbot");
  EXPECT_EQ(make_environment("pointbot")->name(), "pointbot");
  EXPECT_EQ(make_environment("pointbot", {{"horizon", 7}})->max_steps(), 7);
  EXPECT_EQ(find_environment("pointbot").title, "Point Bot");
  try {
    make_environment("pointbot", {{"colour", "red"}});
    ADD_FAILURE() << "an unknown option was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown option colour"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_environment("pointbot", {{"horizon", "long"}}), InvalidArgument);
  try {
    find_environment("nowhere");
    ADD_FAILURE() << "an unknown id was found";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("no environment 'nowhere' (registered: pointbot"), std::string::npos) << e.what();
  }
  EXPECT_THROW(register_environment(find_environment("pointbot")), InvalidArgument);  // a duplicate id
  EXPECT_THROW(register_environment(EnvironmentEntry{}), InvalidArgument);             // no id
}

TEST(Registry, AnEnvironmentOfYourOwnRunsThroughTheExperiment) {
  register_environment(two_goals_entry());
  const std::vector<std::string> ids = environment_ids();
  EXPECT_NE(std::find(ids.begin(), ids.end(), "two_goals"), ids.end());
  EXPECT_EQ(make_environment("two_goals", {{"speed", 0.2}})->feature_names().size(), 2u);
  // what psd reproduce two_goals --quick does once the entry is registered
  const auto dir = (std::filesystem::temp_directory_path() / "psd_two_goals").string();
  std::filesystem::remove_all(dir);
  PolicyExperimentOptions o = find_environment("two_goals").defaults();
  o.out_dir = dir;
  o.quick = true;
  o.seeds = 1;
  o.extras = false;
  const PolicyExperimentReport rep = run_environment_experiment("two_goals", o);
  ASSERT_EQ(rep.table.size(), 8u);  // Demonstrations, BC, GAIL, RAIL, InfoGAIL*, PSD, PSD-alpha*, subdominance minimisation
  EXPECT_EQ(rep.table.front().method, "Demonstrations");
  for (const char* f : {"table2_two_goals.csv", "table2_two_goals.md", "summary.md", "config.json", "psd.json",
                        "infogail.json", "training_curves.png"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  const nlohmann::json config = read_run_config(dir + "/config.json");
  EXPECT_EQ(config["command"], "reproduce two_goals");
  EXPECT_EQ(config["learners"]["inputs"]["PSD"]["trainer"]["iterations"], 4);  // the quick budget
  // InfoGAIL* learns a model per labelled mode
  EXPECT_NE(test::read_text(dir + "/infogail.json").find("\"left\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace psd::experiments
