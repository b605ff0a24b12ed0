#include "psd/experiments/pointbot.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "psd/core/error.hpp"
#include "psd/experiments/pointbot_data.hpp"

namespace psd::experiments {

namespace {
const std::string kShipped = std::string(PSD_SOURCE_DIR) + "/data/pointbot";
}  // namespace

TEST(PointBotData, ShippedFilesEqualRegeneratedOnes) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_regen").string();
  const env::PointBot bot;
  write_demonstrations(make_pointbot_demos(bot, 7, false), bot, dir, "demos");
  write_demonstrations(make_pointbot_demos(bot, 7, true), bot, dir, "demos_noisy");
  for (const char* f : {"demos.csv", "demos_steps.csv", "demos_noisy.csv", "demos_noisy_steps.csv"}) {
    const std::string shipped = test::read_text(kShipped + "/" + f);
    ASSERT_FALSE(shipped.empty()) << f;
    EXPECT_EQ(test::read_text(dir + "/" + f), shipped) << f;
  }
  // and they read back into the same trajectories
  const Demonstrations back = read_demonstrations(bot, kShipped, "demos");
  const Demonstrations made = make_pointbot_demos(bot, 7, false);
  ASSERT_EQ(back.trajectories.size(), 10u);
  for (std::size_t d = 0; d < 10; ++d) {
    const auto &b = back.trajectories[d], &m = made.trajectories[d];
    EXPECT_EQ(b.steps, m.steps);
    EXPECT_EQ(b.observations, m.observations);
    EXPECT_EQ(b.actions, m.actions);
    EXPECT_EQ(b.features, m.features);
    EXPECT_EQ(b.terminated, m.terminated);
    EXPECT_EQ(std::vector<double>(m.positions.begin(), m.positions.end() - 2), b.positions);  // the position after the last step is not stored
  }
  EXPECT_EQ(back.labels, made.labels);
  EXPECT_EQ(back.ids, made.ids);
}

TEST(Demonstrations, MalformedStepFilesAreInputErrorsNamingTheFile) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_demos_bad").string();
  const env::PointBot bot;
  write_demonstrations(make_pointbot_demos(bot, 7, false), bot, dir, "demos");
  std::string steps = test::read_text(dir + "/demos_steps.csv");
  const auto second = steps.find('\n', steps.find('\n') + 1);
  std::ofstream(dir + "/demos_steps.csv") << steps.substr(0, second + 1) << "0,5" << steps.substr(steps.find(',', second + 3));
  try {
    read_demonstrations(bot, dir, "demos");
    FAIL() << "a gap in the step index was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("demos_steps.csv:3:2"), std::string::npos) << e.what();
  }
}

TEST(PointBotExperiment, QuickRunWritesTheOutputs) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_quick").string();
  std::filesystem::remove_all(dir);
  PolicyExperimentOptions o = pointbot_options();
  o.out_dir = dir;
  o.data_dir = kShipped;
  o.quick = true;
  const auto rep = run_pointbot(o);
  for (const char* f : {"table2_pointbot.csv", "summary.md", "figure8.png", "figure8.svg", "figure12.png", "figure12.svg",
                        "training_curves.png", "figure11.png", "figure11.svg", "psd.json", "bc.json", "progress_psd.csv",
                        "progress_subdominance.csv", "progress_gail.csv", "progress_rail.csv", "progress_infogail_avoid.csv",
                        "progress_infogail_oblivious.csv", "gail.json", "rail.json", "infogail.json"})
    EXPECT_TRUE(std::filesystem::file_size(dir + "/" + f) > 0) << f;
  // every row of the paper's Table 2, in its order, then subdominance minimisation
  const std::vector<std::string> methods{"Demonstrations", "Behavior Cloning", "GAIL", "RAIL", "InfoGAIL*",
                                         "PSD", "PSD-alpha*", "Subdominance minimisation"};
  ASSERT_EQ(rep.table.size(), methods.size());
  for (std::size_t r = 0; r < methods.size(); ++r) EXPECT_EQ(rep.table[r].method, methods[r]);
  EXPECT_DOUBLE_EQ(rep.table[4].paper_avg, 0.227);  // InfoGAIL*'s row carries the paper's values
  EXPECT_TRUE(std::isnan(rep.table.back().paper_min));  // not in the paper's Table 2
  const std::string t = test::read_text(dir + "/table2_pointbot.csv");
  EXPECT_EQ(t.substr(0, t.find(',')), "method");
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 9);
  const std::string progress = test::read_text(dir + "/progress_psd.csv");
  EXPECT_EQ(std::count(progress.begin(), progress.end(), '\n'), 21);  // header + 20 iterations
  const std::string gail = test::read_text(dir + "/progress_gail.csv");
  EXPECT_EQ(std::count(gail.begin(), gail.end(), '\n'), 6);  // header + 5 iterations
  // the InfoGAIL* mixture file carries both modes, weighted by their five demonstrations each
  const std::string mixture = test::read_text(dir + "/infogail.json");
  EXPECT_NE(mixture.find("\"avoid\""), std::string::npos);
  EXPECT_NE(mixture.find("[0.5,0.5]"), std::string::npos);
}

}  // namespace psd::experiments
