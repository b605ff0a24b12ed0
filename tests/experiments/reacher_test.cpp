// The Reacher data (experts and demonstrations) and the quick experiment.
#include <gtest/gtest.h>

#include "test_util.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "psd/experiments/reacher.hpp"
#include "psd/experiments/data_sets.hpp"
#include "psd/core/file.hpp"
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
  experiments::write_demonstrations(experiments::make_reacher_demos(env, red, yellow, 8), env, dir, "demos_withheld");
  // the same features up to float rounding: a machine with other vector
  // instructions may round the actor's products differently, and the
  // demonstrations do not branch on the state, so differences stay small
  const SampleSet made = io::read_sample_set_csv(dir + "/demos.csv"), shipped = io::read_sample_set_csv(kShipped + "/demos.csv");
  ASSERT_EQ(made.size(), shipped.size());
  EXPECT_EQ(made.ids(), shipped.ids());
  EXPECT_LE((made.features() - shipped.features()).cwiseAbs().maxCoeff(), 1e-6 * shipped.features().cwiseAbs().maxCoeff());
  const SampleSet made_w = io::read_sample_set_csv(dir + "/demos_withheld.csv");
  const SampleSet shipped_w = io::read_sample_set_csv(kShipped + "/demos_withheld.csv");
  ASSERT_EQ(made_w.size(), 30);
  EXPECT_LE((made_w.features() - shipped_w.features()).cwiseAbs().maxCoeff(), 1e-6 * shipped_w.features().cwiseAbs().maxCoeff());
  EXPECT_GT((made_w.features() - made.features()).cwiseAbs().maxCoeff(), 0.01);  // another draw, not a copy
  const auto demos = experiments::read_demonstrations(env, kShipped, "demos");
  ASSERT_EQ(demos.trajectories.size(), 30u);
  EXPECT_EQ(std::count(demos.labels.begin(), demos.labels.end(), "red"), 15);
}

TEST(ReacherData, SharedExpertProbabilityVariant) {
  // targets=same-side-shared-p (docs/readings.md): one p for every demonstration; the
  // share of expert steps per demonstration has mean p, while the schedule's
  // falls from p_max to p_min
  const env::Reacher env;
  const auto red = algo::SacActor::load(kShipped + "/expert_red.json");
  const auto yellow = algo::SacActor::load(kShipped + "/expert_yellow.json");
  experiments::ReacherDemoOptions shared;
  shared.p_max = shared.p_min = 0.85;
  std::vector<double> fraction;
  const auto made = experiments::make_reacher_demos(env, red, yellow, 7, shared, &fraction);
  ASSERT_EQ(fraction.size(), 30u);
  double mean = 0;
  for (double f : fraction) mean += f / 30;
  EXPECT_NEAR(mean, 0.85, 0.03);  // 1500 steps: the sd of the mean is 0.009
  std::vector<double> schedule;
  experiments::make_reacher_demos(env, red, yellow, 7, {}, &schedule);
  double first = 0, last = 0;
  for (int t = 0; t < 2; ++t) {
    first += (schedule[15 * t] + schedule[15 * t + 1] + schedule[15 * t + 2]) / 6;
    last += (schedule[15 * t + 12] + schedule[15 * t + 13] + schedule[15 * t + 14]) / 6;
  }
  EXPECT_GT(first, 0.95);  // p = 1.0, 0.98, 0.96
  EXPECT_LT(last, 0.8);    // p = 0.74, 0.72, 0.7
  // the shipped variant is this generator's output (training seed 7)
  const SampleSet shipped = io::read_sample_set_csv(kShipped + "/" + experiments::kReacherSharedPDir + "/demos.csv");
  const SampleSet mine = env::feature_set(env, made.trajectories);
  ASSERT_EQ(shipped.size(), 30);
  EXPECT_LE((mine.features() - shipped.features()).cwiseAbs().maxCoeff(), 1e-6 * shipped.features().cwiseAbs().maxCoeff());
}

TEST(ReacherData, CalibrationPointsCarryTheStatisticsOfTheirDrawsAndTheRuleOrdersThem) {
  const env::Reacher env;
  const auto red = algo::SacActor::load(kShipped + "/expert_red.json");
  const auto yellow = algo::SacActor::load(kShipped + "/expert_yellow.json");
  const auto grid = experiments::calibrate_reacher_demos(env, red, yellow, {{1.0, 0.7}, {0.5, 0.5}}, 40, 1);
  ASSERT_EQ(grid.size(), 8u);  // 2 schedules x 2 mixings x 2 expert action kinds
  for (std::size_t g = 0; g + 1 < grid.size(); ++g) {
    EXPECT_TRUE(grid[g].eligible() || !grid[g + 1].eligible());  // eligible points first
    if (grid[g].eligible() == grid[g + 1].eligible()) {
      EXPECT_LE(grid[g].distance, grid[g + 1].distance);
    }
  }
  // one point recomputed by hand: training seed 40, withheld seed 41
  const auto& p = grid.front();
  const auto train = experiments::make_reacher_demos(env, red, yellow, 40, p.options);
  const auto test = experiments::make_reacher_demos(env, red, yellow, 41, p.options);
  const auto st = experiments::demonstration_statistics(env::feature_set(env, train.trajectories), train.labels,
                                                        env::feature_set(env, test.trajectories));
  EXPECT_DOUBLE_EQ(p.mean.pareto_avg, st.pareto_avg);
  EXPECT_DOUBLE_EQ(p.mean.correlation[1], st.correlation[1]);
  EXPECT_NEAR(p.distance, st.pareto_min + std::abs(st.pareto_avg - 0.144) + std::abs(st.pareto_max - 0.333), 1e-12);
}

// docs/data.md's Reacher rule on the shipped layout's experts: the layout check and the shared-p grid
TEST(ReacherData, PaperLikeLayoutCheckAndGridFollowTheRule) {
  const env::Reacher env;
  const auto red = algo::SacActor::load(kShipped + "/expert_red.json");
  const auto yellow = algo::SacActor::load(kShipped + "/expert_yellow.json");
  const experiments::PaperLikeReacherLayout layout = experiments::paper_like_reacher_layout(env, red, yellow);
  EXPECT_GE(layout.red_dominates_yellow, 0.0);
  EXPECT_LE(layout.red_dominates_yellow, 1.0);
  EXPECT_EQ(layout.eligible(), layout.red_dominates_yellow == 0 && layout.yellow_dominates_red == 0);
  ASSERT_EQ(layout.grid.size(), 28u);  // 7 shared p x 2 mixings x 2 action kinds
  for (std::size_t i = 0; i < layout.grid.size(); ++i) {
    const auto& g = layout.grid[i];
    EXPECT_EQ(g.options.p_max, g.options.p_min) << "one expert probability per set";
    EXPECT_LT(g.options.p_max, 1.0) << "no demonstration is the expert itself";
    const double d = std::max({std::abs(g.mean.pareto_min) / 0.05, std::abs(g.mean.pareto_avg - 0.144) / 0.05,
                               std::abs(g.mean.pareto_max - 0.333) / 0.06});
    EXPECT_NEAR(g.distance, d, 1e-12);
    if (i > 0) {
      EXPECT_LE(layout.grid[i - 1].distance, g.distance);
    }
  }
  const std::string csv = experiments::paper_like_reacher_csv(layout);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 30);  // the cross-mode line, the header, 28 points
}

TEST(ReacherData, PaperLikeSetIsTheRulesChoiceAndRegenerates) {
  // data/reacher/paper_like/: docs/data.md's rule on the +-60 degree layout's
  // experts, written again here byte for byte
  const std::string shipped = kShipped + "/" + experiments::kReacherPaperLikeDir;
  const env::Reacher& env = experiments::reacher_environment({{"layout", experiments::kReacherPaperLikeLayout}});
  EXPECT_NEAR(env.spec().red[1], -env.spec().yellow[1], 1e-12);  // symmetric about the start direction
  EXPECT_NEAR(env.spec().red[0], env.spec().yellow[0], 1e-12);
  const auto red = algo::SacActor::load(shipped + "/expert_red.json");
  const auto yellow = algo::SacActor::load(shipped + "/expert_yellow.json");
  const auto dir = (std::filesystem::temp_directory_path() / "psd_reacher_paper_like").string();
  std::filesystem::remove_all(dir);
  const experiments::PaperLikeReacherReport r = experiments::write_paper_like_reacher(env, red, yellow, dir);
  EXPECT_TRUE(r.layout.eligible());
  EXPECT_EQ(r.chosen.options.p_max, r.chosen.options.p_min);
  EXPECT_LT(r.chosen.options.p_max, 1.0);
  for (const std::string f : {"calibration.csv", "replication.csv", "demos.csv", "demos_steps.csv", "demos_withheld.csv",
                              "demos_withheld_steps.csv"})
    EXPECT_EQ(read_file(dir + "/" + f), read_file(shipped + "/" + f)) << f;
  // the grid is the layout's committed one
  EXPECT_EQ(read_file(dir + "/calibration.csv"), read_file(shipped + "/layouts/calibration_60.csv"));
  // the headline decision of docs/data.md: the replicated mean d below the same-side set's 2.78
  ASSERT_EQ(r.replications.size(), 5u);
  double mean = 0;
  for (const auto& p : r.replications) mean += experiments::paper_row_distance(p.mean) / 5;
  EXPECT_NEAR(r.replicated_distance, mean, 1e-12);
  const auto row = [&](const std::string& d) {
    const SampleSet train = io::read_sample_set_csv(d + "/demos.csv"), test = io::read_sample_set_csv(d + "/demos_withheld.csv");
    return experiments::demonstration_statistics(train, std::vector<std::string>(static_cast<std::size_t>(train.size()), "x"), test);
  };
  EXPECT_LT(r.replicated_distance, experiments::paper_row_distance(row(kShipped)));
  // the shipped draw's row by the same arithmetic
  const auto st = row(shipped);
  EXPECT_LE(experiments::paper_row_distance(st), 1.0);
}

TEST(ReacherExperiment, QuickRunWritesTheOutputs) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_reacher_quick").string();
  std::filesystem::remove_all(dir);
  experiments::PolicyExperimentOptions o = experiments::reacher_options();
  o.out_dir = dir;
  o.data_dir = kShipped;
  o.quick = true;
  o.seeds = 1;  // (it was set after the run, which then trained the default ten seeds)
  const auto rep = experiments::run_reacher(o);
  const std::vector<std::string> methods{"Demonstrations", "Behavior Cloning", "GAIL", "RAIL", "InfoGAIL*", "PSD",
                                         "PSD-alpha*", "Subdominance minimisation", "PSD-alpha* (ablation: alpha descent)",
                                         "Subdominance minimisation (learned alpha)"};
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
