// The Reacher data (experts and demonstrations) and the quick experiment.
#include <gtest/gtest.h>

#include "test_util.hpp"

#include <filesystem>

#include "psd/experiments/reacher.hpp"
#include "psd/io/csv.hpp"
#include "psd/experiments/reacher_data.hpp"

namespace psd {

namespace {
const std::string kShipped = std::string(PSD_SOURCE_DIR) + "/data/reacher";
}  // namespace

TEST(ReacherData, RegeneratingFromTheShippedExpertsReproducesTheFeatures) {
  const env::Reacher env;
  const auto red = algo::SacActor::load(kShipped + "/expert_red.json");
  const auto yellow = algo::SacActor::load(kShipped + "/expert_yellow.json");
  const auto dir = (std::filesystem::temp_directory_path() / "psd_reacher_regen").string();
  experiments::write_demonstrations(experiments::make_reacher_demos(env, red, yellow, 7), env, dir, "demos");
  // the same features up to float rounding: a machine with other vector
  // instructions may round the actor's products differently, and the
  // demonstrations do not branch on the state, so differences stay small
  const SampleSet made = io::read_sample_set_csv(dir + "/demos.csv"), shipped = io::read_sample_set_csv(kShipped + "/demos.csv");
  ASSERT_EQ(made.size(), shipped.size());
  EXPECT_EQ(made.ids(), shipped.ids());
  EXPECT_LE((made.features() - shipped.features()).cwiseAbs().maxCoeff(), 1e-6 * shipped.features().cwiseAbs().maxCoeff());
  const auto demos = experiments::read_demonstrations(env, kShipped, "demos");
  ASSERT_EQ(demos.trajectories.size(), 30u);
  EXPECT_EQ(std::count(demos.labels.begin(), demos.labels.end(), "red"), 15);
}

TEST(ReacherExperiment, QuickRunWritesTheOutputs) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_reacher_quick").string();
  std::filesystem::remove_all(dir);
  experiments::PolicyExperimentOptions o = experiments::reacher_options();
  o.out_dir = dir;
  o.data_dir = kShipped;
  o.quick = true;
  const auto rep = experiments::run_reacher(o);
  o.seeds = 1;
  const std::vector<std::string> methods{"Demonstrations", "Behavior Cloning", "GAIL", "RAIL", "InfoGAIL*", "PSD",
                                         "PSD-alpha*", "Subdominance minimisation", "PSD-alpha* (descent alpha, ablation)"};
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
