// SAC on a one-dimensional toy task, and the Reacher data and experiment.
#include <gtest/gtest.h>

#include "test_util.hpp"

#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "psd/core/rng.hpp"
#include "psd/experiments/reacher.hpp"
#include "psd/experiments/reacher_data.hpp"
#include "psd/learn/sac.hpp"

namespace psd {

namespace {

// x in [-1, 1], action moves it by 0.2 a; the reward is -|x - 0.5|; 20 steps
struct ToyState : env::EnvState {
  double x = 0;
};
class Toy : public env::Environment {
 public:
  std::string name() const override { return "toy"; }
  int observation_size() const override { return 1; }
  int action_size() const override { return 1; }
  int max_steps() const override { return 20; }
  std::vector<std::string> feature_names() const override { return {"distance"}; }
  std::unique_ptr<env::EnvState> new_state() const override { return std::make_unique<ToyState>(); }
  void reset(env::EnvState& s, std::uint64_t seed, float* obs) const override {
    auto& t = static_cast<ToyState&>(s);
    Rng rng(seed);
    t.x = -0.5 + 0.2 * (rng.uniform() - 0.5);
    t.t = 0;
    obs[0] = static_cast<float>(t.x);
  }
  env::StepOutcome step(env::EnvState& s, const float* a, float* obs, double* f) const override {
    auto& t = static_cast<ToyState&>(s);
    t.x = std::clamp(t.x + 0.2 * std::clamp(static_cast<double>(a[0]), -1.0, 1.0), -1.0, 1.0);
    ++t.t;
    f[0] += std::abs(t.x - 0.5);
    obs[0] = static_cast<float>(t.x);
    return {false, t.t >= 20};
  }
};

const std::string kShipped = std::string(PSD_SOURCE_DIR) + "/data/reacher";

}  // namespace

TEST(Sac, ImprovesTheReturnOnAOneDimensionalTask) {
  const Toy toy;
  learn::SacOptions o;
  o.total_steps = 1600;
  o.start_steps = 200;
  o.update_after = 200;
  o.hidden = 32;
  o.batch_size = 64;
  o.learning_rate = 3e-3;
  o.seed = 1;
  const auto r = learn::train_sac(toy, [](const float*, const float*, const double* f) { return -f[0]; }, o);
  ASSERT_GE(r.episode_returns.size(), 20u);
  const double first = std::accumulate(r.episode_returns.begin(), r.episode_returns.begin() + 5, 0.0) / 5;
  const double last = std::accumulate(r.episode_returns.end() - 5, r.episode_returns.end(), 0.0) / 5;
  EXPECT_GT(last, first + 2.0) << "first " << first << " last " << last;
}

TEST(ReacherData, RegeneratingFromTheShippedExpertsReproducesTheFeatures) {
  const env::Reacher env;
  const int h = experiments::kReacherExpertHidden;
  const auto red = learn::SacActor::load(kShipped + "/expert_red.pt", 10, 2, h);
  const auto yellow = learn::SacActor::load(kShipped + "/expert_yellow.pt", 10, 2, h);
  const auto dir = (std::filesystem::temp_directory_path() / "psd_reacher_regen").string();
  experiments::write_reacher_demos(experiments::make_reacher_demos(env, red, yellow, 7), env, dir);
  EXPECT_EQ(test::read_text(dir + "/demos.csv"), test::read_text(kShipped + "/demos.csv"));
  const auto demos = experiments::read_reacher_demos(env, kShipped);
  ASSERT_EQ(demos.trajectories.size(), 30u);
  EXPECT_EQ(std::count(demos.labels.begin(), demos.labels.end(), "red"), 15);
}

TEST(ReacherExperiment, QuickRunWritesTheOutputs) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_reacher_quick").string();
  std::filesystem::remove_all(dir);
  experiments::ReacherOptions o;
  o.out_dir = dir;
  o.data_dir = kShipped;
  o.quick = true;
  const auto rep = experiments::run_reacher(o);
  const std::vector<std::string> methods{"Demonstrations", "Behavior Cloning", "GAIL", "RAIL", "InfoGAIL*",
                                         "PSD", "PSD-alpha*", "Subdominance minimisation"};
  ASSERT_EQ(rep.table.size(), methods.size());
  for (std::size_t r = 0; r < methods.size(); ++r) EXPECT_EQ(rep.table[r].method, methods[r]);
  EXPECT_DOUBLE_EQ(rep.table[4].paper_min, 0.409);  // InfoGAIL*'s Reacher row of the paper
  for (const char* f : {"table2_reacher.csv", "summary.md", "figure_reacher.png", "figure_reacher.svg", "psd.json",
                        "progress_psd.csv", "progress_gail.csv", "progress_rail.csv", "progress_infogail_red.csv",
                        "progress_infogail_yellow.csv", "progress_subdominance.csv", "infogail.json"})
    EXPECT_TRUE(std::filesystem::file_size(dir + "/" + f) > 0) << f;
  const std::string progress = test::read_text(dir + "/progress_psd.csv");
  EXPECT_EQ(std::count(progress.begin(), progress.end(), '\n'), 11);  // header + 10 iterations
  EXPECT_GT(rep.table[0].mode_share, 0.3);  // the demonstrations serve both targets
  EXPECT_LT(rep.table[0].mode_share, 0.7);
}

}  // namespace psd
