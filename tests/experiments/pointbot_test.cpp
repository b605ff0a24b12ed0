#include "psd/experiments/pointbot.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/policy_tables.hpp"
#include "psd/core/error.hpp"
#include "psd/core/sha256.hpp"
#include "psd/core/version.hpp"
#include "psd/experiments/aggregate.hpp"
#include "psd/experiments/run_config.hpp"
#include "psd/experiments/demonstration_statistics.hpp"
#include "psd/experiments/pointbot_data.hpp"
#include "psd/experiments/study.hpp"
#include "psd/experiments/table2_claims.hpp"

namespace psd::experiments {

namespace {
const std::string kShipped = std::string(PSD_SOURCE_DIR) + "/data/pointbot";
// the headline demonstrations inside it (docs/data.md)
const std::string kHeadlineData = kShipped + "/" + kPointBotPaperLikeDir;
std::vector<std::string> bot_features() { return env::PointBot().feature_names(); }
}  // namespace

// docs/data.md's rule, carried out again: the grid, the replication, the
// chosen point frozen in paper_like_click_options(), and the shipped files.
TEST(PointBotData, PaperLikeSetIsTheRulesChoiceAndRegenerates) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_paper_like").string();
  std::filesystem::remove_all(dir);
  const env::PointBot bot;
  const PaperLikeReport r = write_paper_like_pointbot(bot, dir);
  const env::ClickDemonstratorOptions frozen = paper_like_click_options();
  EXPECT_EQ(r.chosen.options.waypoint_spread, frozen.waypoint_spread);
  EXPECT_EQ(r.chosen.options.partial_avoiders, frozen.partial_avoiders);
  EXPECT_EQ(r.chosen.options.click_noise, frozen.click_noise);
  ASSERT_EQ(r.replications.size(), 5u);
  // the grid is sorted by the rule: distance first
  const std::vector<ClickCalibrationPoint> grid = calibrate_click_demonstrator(bot, click_calibration_grid(), 1000, 5);
  ASSERT_EQ(grid.size(), 120u);
  for (std::size_t i = 1; i < grid.size(); ++i) EXPECT_LE(grid[i - 1].distance, grid[i].distance);
  // the distance of docs/data.md by hand: max(0 / .05, |.180 - .222| / .05, |.4222 - .444| / .06)
  EXPECT_NEAR(paper_row_distance(0.0, 0.18, 0.422222, kPaperPointBotDemonstrationsRow), 0.84, 1e-4);
  const std::string shipped = kShipped + "/" + kPointBotPaperLikeDir;
  for (const char* f : {"calibration.csv", "replication.csv", "demos.csv", "demos_steps.csv", "demos_withheld.csv",
                        "demos_withheld_steps.csv", "demos_noisy.csv", "demos_noisy_steps.csv"}) {
    const std::string text = test::read_text(shipped + "/" + f);
    ASSERT_FALSE(text.empty()) << f;
    EXPECT_EQ(test::read_text(dir + "/" + f), text) << f;
  }
  // two modes of five; the avoiders cross no box, the oblivious cross both
  const Demonstrations d = read_demonstrations(bot, shipped, "demos");
  ASSERT_EQ(d.trajectories.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(d.labels[i], i < 5 ? "avoid" : "oblivious");
    EXPECT_TRUE(d.trajectories[i].terminated) << "a demonstration is kept only at the goal";
    if (i < 5) EXPECT_EQ(d.trajectories[i].features[0], 0.0) << i;
    else EXPECT_GT(d.trajectories[i].features[0], 0.0) << i;
  }
  std::filesystem::remove_all(dir);
}

TEST(PointBotData, ShippedFilesEqualRegeneratedOnes) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_regen").string();
  const env::PointBot bot;
  write_demonstrations(make_pointbot_demos(bot, 7, false), bot, dir, "demos");
  write_demonstrations(make_pointbot_demos(bot, 7, true), bot, dir, "demos_noisy");
  write_demonstrations(make_pointbot_demos(bot, kPointBotWithheldSeed, false), bot, dir, "demos_withheld");
  for (const char* f : {"demos.csv", "demos_steps.csv", "demos_noisy.csv", "demos_noisy_steps.csv", "demos_withheld.csv",
                        "demos_withheld_steps.csv"}) {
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

TEST(PointBotExperiment, ComputeWritesOnlyCheckpointsAndLiveLogsAndReportsEachSeedOnce) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_compute").string();
  std::filesystem::remove_all(dir);
  PolicyExperimentOptions o = pointbot_options();
  o.out_dir = dir;
  o.data_dir = kShipped;
  o.quick = true;
  o.extras = false;
  o.seeds = 1;
  const PolicyExperiment x = pointbot_experiment(o);
  std::vector<std::uint64_t> seeds_done;
  const PolicyExperimentReport rep = compute_policy_experiment(x, o, [&](const SeedOutputs& s) {
    seeds_done.push_back(s.seed);
    EXPECT_EQ(s.dir, dir);
    bool has_psd = false;
    for (const TextFile& f : s.files) has_psd = has_psd || f.name == "psd.json";
    EXPECT_TRUE(has_psd);
  });
  EXPECT_EQ(seeds_done, std::vector<std::uint64_t>{0});
  // the learners' checkpoints and live training logs are the only files
  int live_logs = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string name = entry.path().filename().string();
    if (entry.path().parent_path().filename() == "checkpoints") continue;
    EXPECT_EQ(name.rfind("progress_", 0), 0u) << entry.path();
    ++live_logs;
  }
  EXPECT_EQ(live_logs, 7);  // PSD, PSD-alpha*, subdominance, GAIL, RAIL, InfoGAIL*'s two modes
  // a live log holds every iteration (the quick budget's 20)
  const std::string live_psd = test::read_text(dir + "/progress_psd.csv");
  EXPECT_EQ(std::count(live_psd.begin(), live_psd.end(), '\n'), 1 + x.quick.iterations);
  EXPECT_TRUE(rep.files.empty());
  ASSERT_EQ(rep.seed_outputs.size(), 1u);
  EXPECT_FALSE(rep.training_curves.empty());
  EXPECT_EQ(rep.figure_rollouts.at(Learner::kPsd).size(), static_cast<std::size_t>(x.quick.eval_rollouts));
  const std::vector<std::string> written = write_policy_experiment(x, o, rep);
  EXPECT_TRUE(std::filesystem::file_size(dir + "/table2_pointbot.csv") > 0);
  EXPECT_EQ(test::read_text(dir + "/summary.md"), rep.summary);
  EXPECT_FALSE(std::filesystem::exists(dir + "/psd.json"));  // a seed's files are write_seed_outputs'
  EXPECT_EQ(write_seed_outputs(x, o, rep.seed_outputs.front()).size(), rep.seed_outputs.front().files.size());
  EXPECT_TRUE(std::filesystem::file_size(dir + "/psd.json") > 0);
  // the finished log replaced the live one: for a run never stopped, the same bytes
  EXPECT_EQ(test::read_text(dir + "/progress_psd.csv"), live_psd);
}

TEST(PointBotExperiment, QuickRunWritesTheOutputs) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_quick").string();
  std::filesystem::remove_all(dir);
  PolicyExperimentOptions o = pointbot_options();
  o.out_dir = dir;
  o.data_dir = kShipped;
  o.quick = true;
  o.seeds = 2;
  const auto rep = run_pointbot(o);
  for (const char* f : {"table2_pointbot.csv", "table2_pointbot_seed_0.csv", "table2_pointbot_seed_1.csv", "summary.md",
                        "figure8.png", "figure8.svg", "figure12.png", "figure12.svg", "training_curves.png", "figure11.png",
                        "figure11.svg", "psd.json", "bc.json", "progress_psd.csv", "progress_psd_alpha_descent.csv",
                        "progress_subdominance.csv", "progress_gail.csv", "progress_rail.csv", "progress_infogail_avoid.csv",
                        "progress_infogail_oblivious.csv", "gail.json", "rail.json", "infogail.json", "seed_1/psd.json",
                        "seed_1/progress_psd_alpha.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f) && std::filesystem::file_size(dir + "/" + f) > 0) << f;
  // every row of the paper's Table 2, in its order, then subdominance minimisation and the extras: the
  // descent ablation and subdominance minimisation with a learned alpha
  const std::vector<std::string> methods{"Demonstrations", "Behavior Cloning", "GAIL", "RAIL", "InfoGAIL*", "PSD", "PSD-alpha*",
                                         "Subdominance minimisation", "PSD-alpha* (ablation: alpha descent)",
                                         "Subdominance minimisation (learned alpha)"};
  ASSERT_EQ(rep.table.size(), methods.size());
  for (std::size_t r = 0; r < methods.size(); ++r) EXPECT_EQ(rep.table[r].method, methods[r]);
  EXPECT_DOUBLE_EQ(rep.table[4].paper_avg, 0.227);  // InfoGAIL*'s row carries the paper's values
  EXPECT_TRUE(std::isnan(rep.table.back().paper_min));  // not in the paper's Table 2
  // the table holds the mean and the spread of the two seeds' rows
  ASSERT_EQ(rep.per_seed.size(), 2u);
  for (std::size_t r = 0; r < methods.size(); ++r) {
    const double a = rep.per_seed[0][r].pareto_avg, b = rep.per_seed[1][r].pareto_avg;
    EXPECT_NEAR(rep.table[r].pareto_avg, (a + b) / 2, 1e-12) << methods[r];
    EXPECT_NEAR(rep.table[r].sd.pareto_avg, std::abs(a - b) / 2, 1e-12) << methods[r];
    EXPECT_EQ(rep.table[r].seeds, 2);
    ASSERT_EQ(rep.table[r].first_order.size(), 3u);
  }
  // the Demonstrations row is the training set scored against the withheld one, not against itself
  const env::PointBot bot;
  const Demonstrations train = read_demonstrations(bot, kHeadlineData, "demos"),
                       test = read_demonstrations(bot, kHeadlineData, "demos_withheld");
  const SampleSet train_set = env::feature_set(bot, train.trajectories), test_set = env::feature_set(bot, test.trajectories);
  const auto withheld = demonstration_statistics(train_set, train.labels, test_set);
  const auto in_sample = demonstration_statistics(train_set, train.labels, train_set);
  EXPECT_DOUBLE_EQ(rep.table[0].pareto_avg, withheld.pareto_avg);
  EXPECT_DOUBLE_EQ(rep.table[0].pareto_min, withheld.pareto_min);
  EXPECT_GE(in_sample.pareto_min, 0.1);  // each demonstration dominates itself
  EXPECT_NE(in_sample.pareto_avg, withheld.pareto_avg);
  const std::string t = test::read_text(dir + "/table2_pointbot.csv");
  EXPECT_EQ(t.substr(0, t.find('\n')),
            "method,pareto_min,pareto_avg,pareto_max,stochastic_rate,strict_rate,strict_rate_standardized,obstacle_free_fraction,"
            "first_order_gray_steps,first_order_white_steps,first_order_goal_distance,pareto_min_sd,pareto_avg_sd,pareto_max_sd,"
            "stochastic_rate_sd,strict_rate_sd,strict_rate_standardized_sd,obstacle_free_fraction_sd,first_order_gray_steps_sd,"
            "first_order_white_steps_sd,first_order_goal_distance_sd,seeds,paper_pareto_min,paper_pareto_avg,paper_pareto_max,"
            "paper_stochastic,reading");
  EXPECT_NE(t.find(",headline\n"), std::string::npos);  // the headline reading, on every row
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 11);  // the header and ten rows
  {  // every row has the header's number of fields (no method name may carry a comma)
    std::istringstream lines(t);
    std::string line;
    std::getline(lines, line);
    const auto fields = std::count(line.begin(), line.end(), ',');
    while (std::getline(lines, line)) EXPECT_EQ(std::count(line.begin(), line.end(), ','), fields) << line;
  }
  const std::string progress = test::read_text(dir + "/progress_psd.csv");
  EXPECT_EQ(std::count(progress.begin(), progress.end(), '\n'), 21);  // header + 20 iterations
  const std::string gail = test::read_text(dir + "/progress_gail.csv");
  EXPECT_EQ(std::count(gail.begin(), gail.end(), '\n'), 6);  // header + 5 iterations
  // the InfoGAIL* mixture file carries both modes, weighted by their five demonstrations each
  const std::string mixture = test::read_text(dir + "/infogail.json");
  EXPECT_NE(mixture.find("\"avoid\""), std::string::npos);
  EXPECT_NE(mixture.find("[0.5,0.5]"), std::string::npos);
  // the summary counts the seeds on which each claim holds
  EXPECT_NE(test::read_text(dir + "/summary.md").find("the seeds' own tables: "), std::string::npos);
  EXPECT_NE(test::read_text(dir + "/summary.md").find("90% interval ["), std::string::npos);
  ASSERT_EQ(rep.verdicts.size(), 6u);
  EXPECT_EQ(rep.verdicts[0].seeds, 2);
  const std::string verdicts = test::read_text(dir + "/claims.csv");
  EXPECT_EQ(verdicts.substr(0, verdicts.find('\n')), "claim,verdict,estimate,ci_low,ci_high,competitor,seeds");
  EXPECT_EQ(std::count(verdicts.begin(), verdicts.end(), '\n'), 7);
  EXPECT_NE(test::read_text(dir + "/summary.md").find("Readings (docs/readings.md): headline."), std::string::npos);
  ASSERT_EQ(rep.claims.size(), 6u);
  ASSERT_EQ(rep.claims_per_seed.size(), 2u);

  // psd aggregate of the per-seed tables gives the table's cells
  AggregateOptions agg;
  agg.inputs = {dir + "/table2_pointbot_seed_0.csv", dir + "/table2_pointbot_seed_1.csv"};
  agg.metrics = {"pareto_min", "pareto_avg", "strict_rate"};
  const AggregateReport cells = aggregate(agg);
  for (const AggregateCell& c : cells.cells) {
    const PolicyRow& row = find_row(rep.table, c.method);
    const double want = c.metric == "pareto_min" ? row.pareto_min : c.metric == "pareto_avg" ? row.pareto_avg : row.strict_rate;
    EXPECT_NEAR(c.mean, want, 1e-6) << c.method << " " << c.metric;  // the per-seed files keep 6 decimals
  }
  // config.json: the options as given, the seeds, the data with digests, every learner's inputs
  const nlohmann::json config = read_run_config(dir + "/config.json");
  EXPECT_EQ(config["command"], "reproduce pointbot");
  EXPECT_EQ(config["psd"]["build_fingerprint"], build_fingerprint());
  EXPECT_EQ(config["seeds"], nlohmann::json({0, 1}));
  EXPECT_EQ(config["options"]["quick"], true);
  EXPECT_EQ(config["budgets"]["iterations"], 20);  // what --quick set
  ASSERT_EQ(config["data"].size(), 6u);            // training, withheld and noisy sets, two files each
  EXPECT_EQ(config["data"][0]["path"], kHeadlineData + "/demos.csv");
  EXPECT_EQ(config["data"][0]["sha256"], sha256_file(kHeadlineData + "/demos.csv"));
  EXPECT_EQ(config["learners"]["inputs"]["PSD-alpha*"]["trainer"]["learn_alpha"], true);
  EXPECT_EQ(config["learners"]["inputs"]["GAIL"]["trainer"]["iterations"], 5);
  // read back (another output folder) it reruns the table byte for byte
  const std::string again = dir + "_again";
  std::filesystem::remove_all(again);
  PolicyExperimentOptions back = options_from_json(config["options"], pointbot_options());
  back.out_dir = again;
  run_pointbot(back);
  for (const char* f : {"table2_pointbot.csv", "table2_pointbot.md", "table2_pointbot_seed_1.csv", "psd.json",
                        "seed_1/psd_alpha.json", "infogail.json", "seed_1/rail.json"})
    EXPECT_EQ(test::read_text(again + "/" + f), test::read_text(dir + "/" + f)) << f;
  std::filesystem::remove_all(again);
}

TEST(PointBotExperiment, EvaluationOnlyReadingsRescoreTheSameUnits) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_scoring").string();
  std::filesystem::remove_all(dir);
  PolicyExperimentOptions o = pointbot_options();
  o.out_dir = dir;
  o.data_dir = kShipped;
  o.iterations = o.alpha_iterations = 3;
  o.gail_iterations = 2;
  o.eval_rollouts = 300;
  o.num_weights = 100;
  o.extras = false;
  o.seeds = 1;
  o.cache_dir = dir + "/cache";
  const auto table_of = [&](const std::string& reading) {
    PolicyExperimentOptions r = o;
    if (!reading.empty()) r.readings.set(reading);
    const PolicyExperimentReport rep = compute_policy_experiment(pointbot_experiment(r), r);
    if (!reading.empty()) {
      EXPECT_EQ(rep.units.computed, 0) << reading;  // nothing trained again
    }
    return rep.table;
  };
  const auto head = table_of("");
  const auto loo = table_of("demo-row=loo");
  const auto cube = table_of("theta=cube");
  const auto first200 = table_of("eval-rollouts=200");
  const std::string demos = to_string(Learner::kDemonstrations), psd = to_string(Learner::kPsd);
  // demo-row=loo: the Demonstrations row's Pareto dominance in ninths, every learner's row unchanged
  EXPECT_NEAR(find_row(loo, demos).pareto_max * 9, std::round(find_row(loo, demos).pareto_max * 9), 1e-12);
  EXPECT_NE(find_row(loo, demos).pareto_avg, find_row(head, demos).pareto_avg);
  EXPECT_EQ(find_row(loo, psd).pareto_avg, find_row(head, psd).pareto_avg);
  EXPECT_EQ(find_row(loo, psd).strict_rate, find_row(head, psd).strict_rate);
  // theta=cube: other reward weights, the same Pareto dominance
  EXPECT_EQ(find_row(cube, psd).pareto_avg, find_row(head, psd).pareto_avg);
  EXPECT_EQ(find_row(cube, demos).pareto_avg, find_row(head, demos).pareto_avg);
  // eval-rollouts=200: the first 200 of the 300 rollouts; the Demonstrations row needs no rollouts
  EXPECT_EQ(find_row(first200, demos).pareto_avg, find_row(head, demos).pareto_avg);
  bool moved = false;
  for (const char* m : {"Behavior Cloning", "GAIL", "RAIL", "InfoGAIL*", "PSD", "PSD-alpha*"})
    moved = moved || find_row(first200, m).pareto_avg != find_row(head, m).pareto_avg ||
            find_row(first200, m).mode_share != find_row(head, m).mode_share;
  EXPECT_TRUE(moved);
  std::filesystem::remove_all(dir);
}

TEST(PointBotExperiment, EditedCodeRetrainsEveryUnitUnlessReuseIsAsked) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_fingerprint").string();
  std::filesystem::remove_all(dir);
  PolicyExperimentOptions o = pointbot_options();
  o.out_dir = dir;
  o.data_dir = kShipped;
  o.quick = true;
  o.extras = false;
  o.seeds = 1;
  o.cache_dir = dir + "/cache";
  const PolicyExperiment x = pointbot_experiment(o);
  const PolicyExperimentReport first = compute_policy_experiment(x, o);
  // behaviour cloning, PSD, PSD-alpha*, subdominance minimisation, GAIL, RAIL, InfoGAIL*, BC's evaluation
  EXPECT_EQ(first.units.computed, 8);
  EXPECT_EQ(compute_policy_experiment(x, o).units.reused, 8);  // the same code: every unit read
  // the same options under edited code (another fingerprint): every unit trained again
  PolicyExperimentOptions edited = o;
  edited.code_fingerprint = std::string(64, 'e');
  const PolicyExperimentReport second = compute_policy_experiment(x, edited);
  EXPECT_EQ(second.units.computed, 8);
  EXPECT_EQ(second.units.reused + second.units.reused_other_build, 0);
  EXPECT_EQ(table_csv(second.table, bot_features(), "share", "headline"), table_csv(first.table, bot_features(), "share", "headline"));
  // reuse across builds, asked for: read, counted and recorded
  PolicyExperimentOptions reuse = o;
  reuse.code_fingerprint = std::string(64, 'f');
  reuse.reuse_units_across_builds = true;
  const PolicyExperimentReport third = compute_policy_experiment(x, reuse);
  EXPECT_EQ(third.units.computed, 0);
  EXPECT_EQ(third.units.reused_other_build, 8);
  EXPECT_EQ(third.config["cache"]["reuse_units_across_builds"], true);
  EXPECT_EQ(third.config["cache"]["units"]["reused_other_build"], 8);
  std::filesystem::remove_all(dir);
}

TEST(PointBotExperiment, StudyReusesTheUnitsAReadingDoesNotTouch) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_pointbot_study").string();
  std::filesystem::remove_all(dir);
  StudyOptions s;
  s.experiment = pointbot_options();
  s.experiment.out_dir = dir;
  s.experiment.data_dir = kShipped;
  s.experiment.quick = true;
  s.experiment.seeds = 1;
  s.scope = ReadingScope::kPointBot;
  s.title = "Point Bot";
  const auto units = [&] {
    int n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir + "/cache")) n += e.path().extension() == ".unit" ? 1 : 0;
    return n;
  };
  s.only = {"headline"};
  const StudyReport headline = run_study(s, run_pointbot);
  // BC and noisy BC, six Algorithm 1 runs, GAIL, RAIL, InfoGAIL*, the two BCs' evaluations
  EXPECT_EQ(units(), 13);
  s.only = {"scoring=training-loo"};
  const StudyReport loo = run_study(s, run_pointbot);
  // evaluation only (and no extras): no new unit
  EXPECT_EQ(units(), 13);
  s.only = {"lambda=reciprocal"};
  const StudyReport lambda = run_study(s, run_pointbot);
  EXPECT_EQ(units(), 15);  // PSD and PSD-alpha* again; subdominance minimisation reads no lambda
  const auto& h = headline.rows.at(0).report.table;
  const auto& l = lambda.rows.at(0).report.table;
  for (const char* m : {to_string(Learner::kBehaviorCloning), to_string(Learner::kGail), to_string(Learner::kSubdominance)})
    EXPECT_EQ(find_row(h, m).pareto_avg, find_row(l, m).pareto_avg) << m;  // the same units, the same numbers
  // leave-one-out scoring: the Demonstrations row in ninths, every learner scored against the training set
  const auto& d = find_row(loo.rows.at(0).report.table, Learner::kDemonstrations);
  EXPECT_NEAR(d.pareto_max * 9, std::round(d.pareto_max * 9), 1e-12);
  EXPECT_EQ(d.strict_rate, 0.0);
  EXPECT_EQ(d.weak_rate, 1.0);  // the set against itself
  for (const char* f : {"study.csv", "study_claims.csv", "study.md", "study_claims.png", "study_claims.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + f)) << f;
  const std::string claims = test::read_text(dir + "/study_claims.csv");
  EXPECT_EQ(claims.substr(0, claims.find('\n')), "reading,claim,verdict,estimate,ci_low,ci_high,competitor,seeds,seeds_held");
  EXPECT_EQ(std::count(claims.begin(), claims.end(), '\n'), 7);  // header + six claims of the one reading
  EXPECT_NE(test::read_text(dir + "/lambda_reciprocal/table2_pointbot.csv").find(",lambda=reciprocal\n"), std::string::npos);
}

TEST(DemonstrationStatistics, HandWorkedSets) {
  // training: mode a = (1,1), (2,2), (3,0.5); mode b = (0,5); withheld (2,2), (0,6), (4,4)
  Matrix train(4, 2), test(3, 2);
  train << 1, 1, 2, 2, 3, 0.5, 0, 5;
  test << 2, 2, 0, 6, 4, 4;
  const SampleSet tr(train), te(test);
  const auto s = demonstration_statistics(tr, {"a", "a", "a", "b"}, te);
  // (2,2) is dominated by (1,1), (2,2): 2/4; (0,6) by (0,5): 1/4; (4,4) by the three of mode a: 3/4
  EXPECT_DOUBLE_EQ(s.pareto_min, 0.25);
  EXPECT_DOUBLE_EQ(s.pareto_avg, 0.5);
  EXPECT_DOUBLE_EQ(s.pareto_max, 0.75);
  ASSERT_EQ(s.modes, (std::vector<std::string>{"a", "b"}));
  // mode a: x = 1, 2, 3 and y = 1, 2, 0.5: Pearson -0.1147 (by hand: dx = -1, 0, 1; dy = -1/6, 5/6, -2/3)
  EXPECT_NEAR(s.correlation[0], (1.0 / 6 - 2.0 / 3) / std::sqrt(2.0 * (1.0 / 36 + 25.0 / 36 + 4.0 / 9)), 1e-12);
  // (2,2) is dominated by (1,1); (1,1) and (3,0.5) by no other of mode a
  EXPECT_DOUBLE_EQ(s.undominated[0], 2.0 / 3);
  EXPECT_DOUBLE_EQ(s.undominated[1], 1.0);
  const Vector sd = feature_standard_deviation(tr);
  EXPECT_NEAR(sd[0], std::sqrt(1.25), 1e-12);  // x = 1, 2, 3, 0: mean 1.5, squares 0.25 0.25 2.25 2.25
}

}  // namespace psd::experiments
