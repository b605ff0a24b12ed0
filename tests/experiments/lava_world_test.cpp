#include "psd/experiments/lava_world.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "psd/experiments/lava_world_data.hpp"

namespace psd::experiments {

namespace {
const std::string kShipped = std::string(PSD_SOURCE_DIR) + "/data/lava_world";
}  // namespace

TEST(LavaWorldData, ShippedFilesEqualRegeneratedOnes) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_lava_regen").string();
  write_lava_world_data(make_lava_world_data(env::lava_world()), dir);
  for (const char* f : {"candidates.csv", "demos.csv"}) {
    const std::string shipped = test::read_text(kShipped + "/" + f);
    ASSERT_FALSE(shipped.empty()) << f;
    EXPECT_EQ(test::read_text(dir + "/" + f), shipped) << f;
  }
  const auto data = make_lava_world_data(env::lava_world());
  EXPECT_EQ(data.demos.size(), 24);
  EXPECT_GE(data.candidates.size(), 4);
}

TEST(LavaWorldExperiment, QuickRunWritesEveryOutputWithItsColumns) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_lava_quick").string();
  std::filesystem::remove_all(dir);
  LavaWorldOptions o;
  o.out_dir = dir;
  o.data_dir = kShipped;
  o.quick = true;
  o.jobs = 2;
  const auto rep = run_lava_world(o);
  for (const char* f : {"table1.csv", "table1.md", "figure6.csv", "splits.csv", "summary.md", "figure4.png", "figure4.svg",
                        "figure5.png", "figure5.svg", "figure6.png", "figure6.svg"})
    EXPECT_TRUE(std::filesystem::file_size(dir + "/" + f) > 0) << f;
  const std::string table = test::read_text(dir + "/table1.csv");
  EXPECT_EQ(table.substr(0, table.find('\n')),
            "method,pareto_min,pareto_avg,pareto_max,strict_rate,weak_rate,matched_subdominance,certified_fraction,"
            "paper_pareto_min,paper_pareto_avg,paper_pareto_max");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 6);
  ASSERT_EQ(rep.table.size(), 5u);
  EXPECT_EQ(rep.table.back().method, "PSD");
  for (const auto& row : rep.table) {
    EXPECT_GE(row.pareto_min, 0.0);
    EXPECT_LE(row.pareto_min, row.pareto_avg + 1e-12);
    EXPECT_LE(row.pareto_avg, row.pareto_max + 1e-12);
  }
  // PSD dominates the withheld demonstrations more often than the demonstrations themselves
  EXPECT_GT(rep.table.back().strict_rate, rep.table.front().strict_rate);
  const std::string f6 = test::read_text(dir + "/figure6.csv");
  EXPECT_EQ(std::count(f6.begin(), f6.end(), '\n'), 1 + 5 * 11);
  // one worker gives the same numbers
  o.jobs = 1;
  o.out_dir = dir + "_1";
  const auto one = run_lava_world(o);
  for (std::size_t m = 0; m < 5; ++m) EXPECT_EQ(one.table[m].pareto_avg, rep.table[m].pareto_avg);
}

TEST(LavaWorldExperiment, ComputeWritesNothingAndWritingItsReportGivesTheRunsFiles) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_lava_compute").string();
  std::filesystem::remove_all(dir);
  LavaWorldOptions o;
  o.out_dir = dir + "/run";
  o.data_dir = kShipped;
  o.quick = true;
  const LavaWorldReport computed = compute_lava_world(o);
  EXPECT_FALSE(std::filesystem::exists(dir)) << "compute_lava_world wrote into the output folder";
  EXPECT_TRUE(computed.files.empty());
  ASSERT_EQ(computed.splits.size(), 3u * 5u);  // --quick: 3 splits x 5 methods
  EXPECT_EQ(computed.splits.back().split, 2);
  EXPECT_EQ(computed.splits.back().method, "PSD");
  ASSERT_TRUE(computed.figure_data.has_value());
  EXPECT_EQ(computed.figure_data->train.size() + computed.figure_data->test.size(), 24);
  const std::vector<std::string> written = write_lava_world(computed, dir + "/written");
  EXPECT_EQ(written.size(), 11u);
  run_lava_world(o);
  for (const char* f : {"table1.csv", "table1.md", "figure6.csv", "splits.csv"})
    EXPECT_EQ(test::read_text(dir + "/written/" + f), test::read_text(dir + "/run/" + f)) << f;
  // an empty report (another MPI rank's) writes nothing
  EXPECT_TRUE(write_lava_world(LavaWorldReport{}, dir + "/empty").empty());
  EXPECT_FALSE(std::filesystem::exists(dir + "/empty"));
}

}  // namespace psd::experiments
