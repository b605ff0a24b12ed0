#include "psd/experiments/pointbot.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "psd/experiments/pointbot_data.hpp"

namespace psd::experiments {

namespace {
const std::string kShipped = std::string(PSD_SOURCE_DIR) + "/data/pointbot";
}  // namespace

TEST(PointBotData, ShippedFilesEqualRegeneratedOnes) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_regen").string();
  const env::PointBot bot;
  write_pointbot_demos(make_pointbot_demos(bot, 7, false), bot, dir, "demos");
  write_pointbot_demos(make_pointbot_demos(bot, 7, true), bot, dir, "demos_noisy");
  for (const char* f : {"demos.csv", "demos_steps.csv", "demos_noisy.csv", "demos_noisy_steps.csv"}) {
    const std::string shipped = test::read_text(kShipped + "/" + f);
    ASSERT_FALSE(shipped.empty()) << f;
    EXPECT_EQ(test::read_text(dir + "/" + f), shipped) << f;
  }
  // and they read back into trajectories with the same features
  const PointBotDemos back = read_pointbot_demos(bot, kShipped, "demos");
  const PointBotDemos made = make_pointbot_demos(bot, 7, false);
  ASSERT_EQ(back.trajectories.size(), 10u);
  EXPECT_EQ(back.trajectories[0].steps, made.trajectories[0].steps);
  EXPECT_EQ(back.labels, made.labels);
}

TEST(PointBotExperiment, QuickRunWritesTheOutputs) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_quick").string();
  std::filesystem::remove_all(dir);
  PointBotOptions o;
  o.out_dir = dir;
  o.data_dir = kShipped;
  o.quick = true;
  const auto rep = run_pointbot(o);
  for (const char* f : {"table2_pointbot.csv", "summary.md", "figure8.png", "figure8.svg", "figure12.png", "figure12.svg",
                        "training_curves.png", "figure11.png", "figure11.svg", "psd.json", "bc.json", "progress_psd.csv",
                        "progress_subdominance.csv"})
    EXPECT_TRUE(std::filesystem::file_size(dir + "/" + f) > 0) << f;
  ASSERT_EQ(rep.table.size(), 5u);
  EXPECT_EQ(rep.table.back().method, "Subdominance minimisation");
  EXPECT_TRUE(std::isnan(rep.table.back().paper_min));  // not in the paper's Table 2
  const std::string t = test::read_text(dir + "/table2_pointbot.csv");
  EXPECT_EQ(t.substr(0, t.find(',')), "method");
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 6);
  const std::string progress = test::read_text(dir + "/progress_psd.csv");
  EXPECT_EQ(std::count(progress.begin(), progress.end(), '\n'), 21);  // header + 20 iterations
}

}  // namespace psd::experiments
