// The environment registry, and the worked example of docs/environments.md:
// a two-goal line (two_goals.hpp) registered by this test alone, its
// experiment run by the call psd reproduce makes.
#include "psd/experiments/registry.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/experiments/builtin_environments.hpp"
#include "psd/experiments/run_config.hpp"
#include "test_util.hpp"
#include "two_goals.hpp"

namespace psd::experiments {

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

TEST(Registry, GenerateWritesTheShippedDataAndRefusesOptionsNoGeneratorTakes) {
  register_builtin_environments();
  const auto dir = (std::filesystem::temp_directory_path() / "psd_generate_pointbot").string();
  std::filesystem::remove_all(dir);
  GenerateOptions o;
  o.out = dir;
  const GenerateReport r = generate_environment_data("pointbot", o);
  ASSERT_EQ(r.files.size(), 6u);
  const std::string shipped = std::string(PSD_SOURCE_DIR) + "/data/pointbot";
  for (const char* f : {"demos.csv", "demos_steps.csv", "demos_withheld.csv", "demos_noisy.csv"})
    EXPECT_EQ(read_file(dir + "/" + f), read_file(shipped + "/" + f)) << f;
  EXPECT_FALSE(r.messages.empty());
  // combinations no generator takes, refused before anything is written
  const auto refused = [&](GenerateOptions bad, const std::string& word) {
    bad.out = dir + "/refused";
    try {
      generate_environment_data("pointbot", bad);
      ADD_FAILURE() << word << " was accepted";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir + "/refused"));
  };
  GenerateOptions b;
  b.paper_like = true;
  b.end_at_goal = false;
  refused(b, "--paper-like");
  b = {};
  b.experts_dir = "x";
  refused(b, "--experts");
  b = {};
  b.p_max = 2;
  refused(b, "--p-max");
}

TEST(Registry, AnEnvironmentOfYourOwnRunsThroughTheExperiment) {
  register_environment(examples::two_goals_entry());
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
