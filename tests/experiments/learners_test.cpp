// The learner table, and the worked example of docs/learners.md: two
// learners added to an experiment by this test alone, each one row.
#include "psd/experiments/learners.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/options_json.hpp"
#include "psd/core/error.hpp"
#include "psd/experiments/policy_experiment.hpp"
#include "psd/experiments/run_config.hpp"
#include "two_goals.hpp"

namespace psd::experiments {

namespace {

// docs/learners.md, a learner of your own: behaviour cloning trained four
// times as long as the seed's, from scratch, on the training demonstrations.
LearnerSpec long_behavior_cloning() {
  LearnerSpec s;
  s.name = "Behavior Cloning (4x iterations)";
  s.file = "bc_long";
  s.row = 9;  // after every row of Table 2
  const auto options = [](const LearnerUnit& u) {
    algo::BehaviorCloningOptions bc;
    bc.seed = u.training_seed();
    bc.iterations = 4 * (u.options.quick ? u.experiment.quick.bc_iterations : bc.iterations);
    return bc;
  };
  s.work = [](const PolicyExperiment&, const PolicyExperimentOptions&) { return 0.0; };
  s.inputs = [options](const LearnerUnit& u) { return nlohmann::json{{"trainer", options(u)}}; };
  s.train = [options](const LearnerUnit& u) {
    const env::Environment& env = *u.experiment.env;
    const algo::BehaviorCloningResult r =
        algo::behavior_cloning(u.demos().trajectories, env.observation_size(), env.action_size(), options(u));
    LearnerResult out;
    out.rollouts = u.evaluate(r.policy);
    out.files = {{"bc_long.json", r.policy.to_json()}};
    return out;
  };
  return s;
}

// docs/learners.md, a variant of Algorithm 1: PSD with eq. (11)'s signal instead of the experiment's
LearnerSpec psd_with_eq11() {
  Algorithm1Learner a;
  a.name = "PSD (eq. 11 signal)";
  a.file = "psd_eq11";
  a.row = 10;
  a.signal = algo::PsdSignal::kWeightedBestMatch;
  return algorithm1_learner(a);
}

PolicyExperimentOptions quick_options(const std::string& dir) {
  PolicyExperimentOptions o = examples::two_goals_entry().defaults();
  o.out_dir = dir;
  o.quick = true;
  o.seeds = 1;
  o.extras = false;
  return o;
}

}  // namespace

TEST(Learners, Table2sRowsAreThePapersLearners) {
  const std::vector<LearnerSpec> table = table2_learners();
  validate_learners(table);
  std::vector<std::string> names;
  for (const LearnerSpec& l : table) names.push_back(l.name);
  EXPECT_EQ(names, (std::vector<std::string>{"PSD", "PSD-alpha*", "PSD-alpha* (ablation: alpha descent)",
                                             "Subdominance minimisation", "Subdominance minimisation (learned alpha)",
                                             "PSD (noisy demos)", "GAIL", "RAIL", "InfoGAIL*", "Behavior Cloning",
                                             "Behavior Cloning (noisy demos)"}));
  // a table with two rows of one name, or two rows drawing from one stream, is refused
  std::vector<LearnerSpec> twice = table;
  twice.push_back(table.front());
  EXPECT_THROW(validate_learners(twice), InvalidArgument);
  std::vector<LearnerSpec> shared = table;
  shared.push_back(long_behavior_cloning());
  shared.back().stream = "PSD";
  EXPECT_THROW(validate_learners(shared), InvalidArgument);
  std::vector<LearnerSpec> incomplete{long_behavior_cloning()};
  incomplete.front().train = nullptr;
  EXPECT_THROW(validate_learners(incomplete), InvalidArgument);
}

TEST(Learners, StreamsOfANewNameAreItsOwn) {
  const SeedStreams s = pointbot_seed_streams();
  EXPECT_EQ(s.streams_of("PSD").train, 10u);
  EXPECT_EQ(s.streams_of("PSD").eval, 1002u);
  const LearnerStreams a = s.streams_of("Behavior Cloning (4x iterations)"), b = s.streams_of("another learner");
  EXPECT_EQ(a.train, s.streams_of("Behavior Cloning (4x iterations)").train);  // a function of the name
  EXPECT_NE(a.train, b.train);
  EXPECT_NE(a.train, a.eval);
  for (const auto& [name, constants] : s.of) {
    EXPECT_NE(a.train, constants.train) << name;
    EXPECT_NE(a.eval, constants.eval) << name;
  }
}

TEST(Learners, ALearnerOfYourOwnIsOneRow) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_learners_test").string();
  std::filesystem::remove_all(dir);
  // the experiment as it is, then with the two rows added
  PolicyExperiment x = examples::two_goals_entry().experiment({});
  const PolicyExperimentReport before = compute_policy_experiment(x, quick_options(dir + "/before"));
  x.learners.push_back(long_behavior_cloning());
  x.learners.push_back(psd_with_eq11());
  const PolicyExperimentReport after = run_policy_experiment(x, quick_options(dir + "/after"));

  ASSERT_EQ(after.table.size(), before.table.size() + 2);
  EXPECT_EQ(after.table[after.table.size() - 2].method, "Behavior Cloning (4x iterations)");
  EXPECT_EQ(after.table.back().method, "PSD (eq. 11 signal)");
  // the rows already there keep their numbers: a new learner draws from streams of its own
  for (std::size_t r = 0; r < before.table.size(); ++r) {
    EXPECT_EQ(after.table[r].method, before.table[r].method);
    EXPECT_EQ(after.table[r].pareto_avg, before.table[r].pareto_avg) << before.table[r].method;
    EXPECT_EQ(after.table[r].strict_rate, before.table[r].strict_rate) << before.table[r].method;
  }
  // its files, its evaluation and its resolved inputs in config.json
  for (const char* f : {"bc_long.json", "psd_eq11.json", "progress_psd_eq11.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/after/" + f)) << f;
  EXPECT_EQ(after.figure_rollouts.at("Behavior Cloning (4x iterations)").size(),
            static_cast<std::size_t>(x.quick.eval_rollouts));
  const nlohmann::json config = read_run_config(dir + "/after/config.json");
  const nlohmann::json& inputs = config["learners"]["inputs"];
  EXPECT_EQ(inputs["Behavior Cloning (4x iterations)"]["trainer"]["iterations"], 4 * x.quick.bc_iterations);
  const nlohmann::json& eq11 = inputs["PSD (eq. 11 signal)"]["trainer"];
  EXPECT_EQ(eq11["signal"], "weighted-best-match");
  EXPECT_NE(inputs["PSD"]["trainer"]["signal"], "weighted-best-match");
  EXPECT_NE(eq11["seed"], inputs["PSD"]["trainer"]["seed"]);
  std::filesystem::remove_all(dir);
}

}  // namespace psd::experiments
