// The readings of docs/readings.md: each switch does what it says, the
// claims function on hand-made tables, and the unit cache.
#include "psd/experiments/readings.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <cctype>
#include <functional>
#include <set>
#include <sstream>

#include "experiments/policy_tables.hpp"
#include "experiments/policy_units.hpp"
#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/common/batched_rollout.hpp"
#include "psd/algo/common/psd_signal.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/experiments/pointbot.hpp"
#include "psd/experiments/data_sets.hpp"
#include "psd/experiments/pointbot_data.hpp"
#include "psd/experiments/study.hpp"
#include "psd/experiments/table2_claims.hpp"
#include "test_util.hpp"
#include "experiments/unit_cache.hpp"

namespace psd::experiments {

namespace {
const std::string kShipped = std::string(PSD_SOURCE_DIR) + "/data/pointbot";

// the anchors GitHub gives a page's headings: lower case, punctuation but
// '-' and '_' dropped (other scripts' letters kept), spaces as '-'
std::set<std::string> markdown_anchors(const std::string& page) {
  std::set<std::string> anchors;
  std::istringstream lines(page);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("#", 0) != 0) continue;
    const std::size_t text = line.find_first_not_of('#');
    if (text == std::string::npos || line[text] != ' ') continue;
    std::string slug;
    for (std::size_t i = text + 1; i < line.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(line[i]);
      if (c >= 0x80 || std::isalnum(c) || c == '-' || c == '_') slug += static_cast<char>(std::tolower(c));
      else if (c == ' ') slug += '-';
    }
    anchors.insert(slug);
  }
  return anchors;
}

// the settings as JSON, to compare two of them
nlohmann::json settings_json(const ReadingSettings& s) {
  const EvaluationOptions& e = s.evaluation;
  return {{"environment", s.environment},
          {"data_set", s.data_set},
          {"regenerate", s.regenerate_demonstrations},
          {"matching_lambda", s.matching_lambda},
          {"signal", s.signal ? static_cast<int>(*s.signal) : -1},
          {"standardize_features", s.standardize_features},
          {"alpha_update", static_cast<int>(s.alpha_update)},
          {"alpha_selection", static_cast<int>(s.alpha_selection)},
          {"infogail_per_mode_init", s.infogail_per_mode_init},
          {"policy_std", static_cast<int>(s.policy_std)},
          {"evaluation",
           {static_cast<int>(e.scoring), static_cast<int>(e.demo_row), static_cast<int>(e.theta), static_cast<int>(e.theta_features),
            e.scored_rollouts, e.pareto_tolerance}}};
}
}  // namespace

TEST(Readings, ParseLabelAndScope) {
  Readings r;
  EXPECT_EQ(r.label(), "headline");
  EXPECT_TRUE(r.is_headline());
  r.set("episode=fixed-horizon");
  r.set("lambda=per-rollout");
  EXPECT_EQ(r.get("episode"), "fixed-horizon");
  EXPECT_EQ(r.label(), "episode=fixed-horizon;lambda=per-rollout");
  EXPECT_EQ(r.get("lambda"), "per-rollout");
  EXPECT_NO_THROW(r.validate(ReadingScope::kPointBot));
  EXPECT_THROW(r.validate(ReadingScope::kReacher), InvalidArgument);  // Reacher has no episode switch
  EXPECT_THROW(r.set("episode=sometimes"), InvalidArgument);
  EXPECT_THROW(r.set("horizon=fixed"), InvalidArgument);
  EXPECT_THROW(r.set("episode"), InvalidArgument);
  r.set("episode=goal");  // the headline value: no change
  EXPECT_EQ(r.label(), "lambda=per-rollout");
  // lambda's three meanings as our solver's weight on ||gamma||^2
  PolicyExperimentOptions o;
  o.lambda = 1e-3;
  o.rollouts = 30;
  Readings l;
  EXPECT_DOUBLE_EQ(l.settings(o).matching_lambda, 1e-3);
  l.set("lambda=reciprocal");
  EXPECT_DOUBLE_EQ(l.settings(o).matching_lambda, 1e3);
  l.set("lambda=per-rollout");
  EXPECT_DOUBLE_EQ(l.settings(o).matching_lambda, 0.03);
  // the all-literal combinations of docs/readings.md
  // (eq. (10) as printed and C.2's model selection are headlines; episode=goal: docs/readings.md)
  EXPECT_EQ(all_literal_readings(ReadingScope::kPointBot).label(), "alpha-update=descent");
  EXPECT_EQ(all_literal_readings(ReadingScope::kReacher).label(), "alpha-update=descent");
  // the study: headline, every other value alone, all-literal
  const auto study = study_readings(ReadingScope::kPointBot);
  EXPECT_EQ(study.front().name, "headline");
  EXPECT_EQ(study.back().name, "all-literal");
  EXPECT_EQ(study.size(), 23u);  // 21 other values (demos has two), with PG-BROIL's environment's four
  EXPECT_EQ(study_readings(ReadingScope::kReacher).size(), 17u);  // none of Point Bot's own; targets has two others
  // the calibrated demonstrations exist for goal-terminated episodes only
  Readings c;
  c.set("demos=calibrated");
  EXPECT_NO_THROW(c.validate(ReadingScope::kPointBot));
  c.set("episode=fixed-horizon");
  EXPECT_THROW(c.validate(ReadingScope::kPointBot), InvalidArgument);
  // a shipped set and a reading that draws the demonstrations again: no such data
  Readings redrawn;
  redrawn.set("start=uniform");
  EXPECT_NO_THROW(redrawn.validate(ReadingScope::kPointBot));
  redrawn.set("demos=calibrated");
  EXPECT_THROW(redrawn.validate(ReadingScope::kPointBot), InvalidArgument);
}

// Each value is a change of the run's settings in the types of the code that reads them.
TEST(Readings, EachValueChangesTheSettingsItNames) {
  const PolicyExperimentOptions o;
  const ReadingSettings headline = Readings{}.settings(o, ReadingScope::kPointBot);
  EXPECT_TRUE(headline.environment.empty());
  EXPECT_EQ(headline.data_set, kPointBotPaperLikeDir);  // Point Bot's headline set (docs/data.md)
  EXPECT_EQ(Readings{}.settings(o, ReadingScope::kReacher).data_set, kReacherPaperLikeDir);  // targets=symmetric
  EXPECT_FALSE(headline.regenerate_demonstrations);
  EXPECT_EQ(headline.matching_lambda, o.lambda);
  EXPECT_FALSE(headline.signal.has_value());
  EXPECT_EQ(headline.alpha_update, algo::AlphaUpdate::kAscent);
  EXPECT_EQ(headline.alpha_selection, algo::ModelSelection::kCurrentAlpha);  // C.2's words
  const auto with = [&](const char* kv) {
    Readings r;
    r.set(kv);
    return r.settings(o, std::string(kv).rfind("targets", 0) == 0 ? ReadingScope::kReacher : ReadingScope::kPointBot);
  };
  EXPECT_EQ(with("demos=scripted").data_set, "");
  EXPECT_EQ(with("goal-test=position").environment, (nlohmann::json{{"goal_on_state", false}}));
  EXPECT_TRUE(with("goal-test=position").regenerate_demonstrations);
  EXPECT_EQ(with("start=uniform").environment, (nlohmann::json{{"gaussian_start", false}}));
  EXPECT_EQ(with("noise=state").environment, (nlohmann::json{{"noise_on_positions", true}}));
  EXPECT_EQ(with("features=post-step").environment, (nlohmann::json{{"pre_step_features", false}}));
  EXPECT_EQ(with("episode=fixed-horizon").environment, (nlohmann::json{{"end_at_goal", false}}));
  EXPECT_EQ(with("episode=fixed-horizon").data_set, kPointBotFixedHorizonDir);
  EXPECT_EQ(with("demos=calibrated").data_set, kPointBotCalibratedDir);
  EXPECT_EQ(with("targets=same-side-shared-p").data_set, kReacherSharedPDir);
  EXPECT_EQ(with("targets=same-side").data_set, "");
  EXPECT_EQ(with("targets=same-side").environment, nlohmann::json::object());
  {
    Readings r;
    const ReadingSettings reacher = r.settings(PolicyExperimentOptions{}, ReadingScope::kReacher);
    EXPECT_EQ(reacher.data_set, kReacherPaperLikeDir);  // the headline: docs/data.md's set for the +-60 degree targets
    EXPECT_EQ(reacher.environment, (nlohmann::json{{"layout", kReacherPaperLikeLayout}}));
  }
  EXPECT_EQ(with("eq10-baseline=mean").signal, algo::PsdSignal::kDemoNormalization);  // our correction; the headline is the experiment's (printed) eq. (10)
  EXPECT_EQ(with("alpha-update=descent").alpha_update, algo::AlphaUpdate::kDescent);
  EXPECT_EQ(with("alpha-selection=uniform").alpha_selection, algo::ModelSelection::kReferenceAlpha);
  EXPECT_EQ(with("tolerance=1e-6").evaluation.pareto_tolerance, 1e-6);
  EXPECT_TRUE(with("infogail-init=per-mode").infogail_per_mode_init);
  EXPECT_FALSE(headline.infogail_per_mode_init);
  EXPECT_EQ(headline.policy_std, algo::PolicyStd::kState);  // Appendix C: the network gives the std
  EXPECT_EQ(with("policy-std=global").policy_std, algo::PolicyStd::kGlobal);
  EXPECT_EQ(headline.evaluation.pareto_tolerance, 0.0);
  EXPECT_TRUE(with("train-features=standardized").standardize_features);
  EXPECT_EQ(with("scoring=training-loo").evaluation.scoring, Scoring::kTrainingLeaveOneOut);
  EXPECT_EQ(with("theta-features=standardized").evaluation.theta_features, FeatureScale::kStandardized);
  EXPECT_EQ(with("demo-row=loo").evaluation.demo_row, DemoRow::kLeaveOneOut);
  EXPECT_EQ(with("theta=cube").evaluation.theta, ThetaDistribution::kCube);
  EXPECT_EQ(with("eval-rollouts=200").evaluation.scored_rollouts, 200);
  EXPECT_EQ(headline.evaluation.scored_rollouts, 0);
  // every other value of every switch changes something; each switch has its section in docs/readings.md
  const std::string page = test::read_text(std::string(PSD_SOURCE_DIR) + "/docs/readings.md");
  for (const ReadingSwitch& s : reading_catalogue()) {
    const std::string prefix = "docs/readings.md#";
    ASSERT_EQ(s.anchor.rfind(prefix, 0), 0u) << s.key;
    EXPECT_TRUE(markdown_anchors(page).count(s.anchor.substr(prefix.size()))) << s.key << ": " << s.anchor;
    for (std::size_t v = 1; v < s.values.size(); ++v) {
      ReadingSettings changed;
      s.values[v].apply(changed, o);
      ReadingSettings base;
      s.values.front().apply(base, o);
      EXPECT_NE(nlohmann::json(settings_json(changed)), nlohmann::json(settings_json(base))) << s.key << "=" << s.values[v].name;
    }
  }
}

TEST(Readings, FixedHorizonRunsEveryEpisodeToTheHorizon) {
  const env::PointBot& fixed = pointbot_environment({{"end_at_goal", false}});
  const env::PointBot& goal = pointbot_environment();
  ASSERT_FALSE(fixed.spec().end_at_goal);
  const int h = fixed.spec().horizon;
  // the shipped fixed-horizon demonstrations: gray + white = H + 1 on every one (the pre-step count
  // of features=pre-step, PG-BROIL's, with white starting at 1)
  const Demonstrations d = read_demonstrations(fixed, kShipped + "/" + kPointBotFixedHorizonDir, "demos");
  ASSERT_EQ(d.trajectories.size(), 10u);
  for (const auto& t : d.trajectories) {
    EXPECT_EQ(t.steps, h);
    EXPECT_DOUBLE_EQ(t.features[0] + t.features[1], h + 1);
  }
  // a policy's rollouts too, while with goal termination the demonstrator stops early
  const Demonstrations g = read_demonstrations(goal, kShipped, "demos");
  int early = 0;
  for (const auto& t : g.trajectories) early += t.steps < h ? 1 : 0;
  EXPECT_GT(early, 0);
  algo::BehaviorCloningOptions bc;
  bc.iterations = 50;
  const auto policy = algo::behavior_cloning(d.trajectories, fixed.observation_size(), fixed.action_size(), bc).policy;
  algo::RolloutBatchOptions ro;
  ro.count = 5;
  ro.seed = 3;
  for (const auto& t : algo::collect_rollouts(fixed, policy, ro)) {
    EXPECT_EQ(t.steps, h);
    EXPECT_DOUBLE_EQ(t.features[0] + t.features[1], h + 1);
  }
  // counted after each step instead (features=post-step): exactly H
  const env::PointBot& post = pointbot_environment({{"end_at_goal", false}, {"pre_step_features", false}});
  for (const auto& t : algo::collect_rollouts(post, policy, ro)) EXPECT_DOUBLE_EQ(t.features[0] + t.features[1], h);
}

TEST(Readings, CalibratedDemonstratorIsTheGridPointNearestThePaperRow) {
  const env::PointBot& bot = pointbot_environment();
  const auto grid = calibrate_pointbot_demos(bot, {0.1, 0.75}, {0, 5}, 1000, 2);
  ASSERT_EQ(grid.size(), 4u);
  for (std::size_t i = 1; i < grid.size(); ++i) EXPECT_LE(grid[i - 1].distance, grid[i].distance);
  // each point's statistics are the leave-one-out rows of its own draws
  const auto& p = grid.back();
  double avg = 0;
  for (std::uint64_t s : {1000, 1001})
    avg += dominance::leave_one_out_pareto_dominance(env::feature_set(bot, make_pointbot_demos(bot, s, p.options).trajectories),
                                                     Sense::kCost).avg / 2;
  EXPECT_NEAR(p.pareto_avg, avg, 1e-12);
  EXPECT_NEAR(p.distance, p.pareto_min + std::abs(p.pareto_avg - 0.222) + std::abs(p.pareto_max - 0.444), 1e-12);
  // the shipped calibrated set is the front point of the shipped grid, training seed 7
  const std::string shipped = test::read_text(kShipped + "/calibration.csv");
  const std::string front = shipped.substr(shipped.find('\n') + 1);
  env::DemonstratorOptions best;
  best.action_noise = std::stod(front.substr(0, front.find(',')));
  best.waypoint_jitter = std::stod(front.substr(front.find(',') + 1));
  const Demonstrations made = make_pointbot_demos(bot, kPointBotTrainingSeed, best);
  const Demonstrations read = read_demonstrations(bot, kShipped + "/" + kPointBotCalibratedDir, "demos");
  ASSERT_EQ(read.trajectories.size(), made.trajectories.size());
  for (std::size_t i = 0; i < made.trajectories.size(); ++i)
    EXPECT_NEAR((read.trajectories[i].features - made.trajectories[i].features).cwiseAbs().maxCoeff(), 0.0, 1e-9);
}

TEST(Readings, LeaveOneOutNeverComparesADemonstrationWithItself) {
  // three demonstrations on a line, the best first: (1,1) is dominated by
  // neither other (with itself it would count 1/3), (3,3) by both
  Matrix f(3, 2);
  f << 1, 1, 2, 2, 3, 3;
  const auto loo = dominance::leave_one_out_pareto_dominance(SampleSet(f), Sense::kCost);
  EXPECT_DOUBLE_EQ(loo.per_demo[0], 0.0);
  EXPECT_DOUBLE_EQ(loo.per_demo[1], 0.5);
  EXPECT_DOUBLE_EQ(loo.per_demo[2], 1.0);
  EXPECT_DOUBLE_EQ(loo.min, 0.0);
  EXPECT_DOUBLE_EQ(loo.avg, 0.5);
  EXPECT_DOUBLE_EQ(loo.max, 1.0);
  // ten demonstrations give ninths, as the paper's Point Bot row (.222 = 20/90, .444 = 4/9)
  const env::PointBot bot;
  const Demonstrations d = read_demonstrations(bot, kShipped, "demos");
  const auto shipped = dominance::leave_one_out_pareto_dominance(env::feature_set(bot, d.trajectories), Sense::kCost);
  for (double p : shipped.per_demo) EXPECT_NEAR(p * 9, std::round(p * 9), 1e-12) << p;
}

TEST(Readings, PrintedEq10SubtractsTheMatchedSum) {
  // gamma: 2 rollouts x 2 demonstrations; column sums 0.5, 0.5
  Matrix gamma(2, 2), cost(2, 2);
  gamma << 0.4, 0.1, 0.1, 0.4;
  cost << 1, 3, 5, 2;
  // column 0: matched sum 0.4*1 + 0.1*5 = 0.9, mean 1.8; column 1: 0.1*3 + 0.4*2 = 1.1, mean 2.2
  const Vector sum = algo::psd_signal(gamma, cost, algo::PsdSignal::kDemoNormalizationSum);
  EXPECT_NEAR(sum[0], 0.4 * (1 - 0.9) + 0.1 * (3 - 1.1), 1e-15);
  EXPECT_NEAR(sum[1], 0.1 * (5 - 0.9) + 0.4 * (2 - 1.1), 1e-15);
  const Vector mean = algo::psd_signal(gamma, cost, algo::PsdSignal::kDemoNormalization);
  EXPECT_NEAR(mean[0], 0.4 * (1 - 1.8) + 0.1 * (3 - 2.2), 1e-15);
  EXPECT_NEAR(mean.sum(), 0.0, 1e-15);  // the mean centres; the printed sum does not
  EXPECT_GT(sum.sum(), 0.1);
  EXPECT_EQ(algo::parse_psd_signal("demo-normalization-sum"), algo::PsdSignal::kDemoNormalizationSum);
}

TEST(Readings, CurrentAlphaSelectionKeepsTheLowestCurrentObjective) {
  const env::PointBot bot;
  const Demonstrations d = read_demonstrations(bot, kShipped, "demos");
  const SampleSet demos = env::feature_set(bot, d.trajectories);
  algo::BehaviorCloningOptions bc;
  bc.iterations = 50;
  const auto init = algo::behavior_cloning(d.trajectories, bot.observation_size(), bot.action_size(), bc).policy;
  for (const auto selection : {algo::ModelSelection::kCurrentAlpha, algo::ModelSelection::kReferenceAlpha}) {
    algo::PsdTrainerOptions t;
    t.iterations = 8;
    t.rollouts = 6;
    t.learn_alpha = true;
    t.alpha_update = algo::AlphaUpdate::kDescent;
    t.alpha_learning_rate = 0.05;  // alpha moves visibly within 8 iterations
    t.learning_rate = 1e-3;
    t.checkpoint_every = 0;
    t.selection = selection;
    const algo::PsdTrainResult r = algo::train_psd(bot, demos, init, t);
    ASSERT_EQ(r.log.size(), 8u);
    int argmin_current = 0, argmin_reference = 0;
    bool differ = false;
    for (int i = 0; i < 8; ++i) {
      if (r.log[i].objective < r.log[argmin_current].objective) argmin_current = i;
      if (r.log[i].selection_objective < r.log[argmin_reference].selection_objective) argmin_reference = i;
      differ = differ || r.log[i].selection_objective != r.log[i].objective;
    }
    if (selection == algo::ModelSelection::kCurrentAlpha) {
      EXPECT_FALSE(differ);  // the selection compares each iteration's own objective
      EXPECT_EQ(r.best_iteration, argmin_current);
    } else {
      EXPECT_TRUE(differ);  // alpha moved away from uniform: the reference objective is another number
      EXPECT_EQ(r.best_iteration, argmin_reference);
    }
  }
}

namespace {
PolicyRow row(const char* method, double min, double avg, double strict, double share) {
  PolicyRow r;
  r.method = method;
  r.pareto_min = min;
  r.pareto_avg = avg;
  r.pareto_max = avg;
  r.strict_rate = strict;
  r.strict_rate_standardized = 1 - strict;  // the other scale ranks the learners the other way
  r.mode_share = share;
  return r;
}
std::vector<PolicyRow> hand_table() {
  return {row(to_string(Learner::kDemonstrations), 0, 0.2, 0, 0.4),  row(to_string(Learner::kBehaviorCloning), 0.01, 0.15, 0, 0.3),
          row(to_string(Learner::kGail), 0, 0.05, 0.2, 0),          row(to_string(Learner::kRail), 0, 0.02, 0, 1),
          row(to_string(Learner::kInfoGail), 0, 0.3, 0.1, 0.45),    row(to_string(Learner::kPsd), 0.05, 0.25, 0.4, 0.45),
          row(to_string(Learner::kPsdAlpha), 0.06, 0.3, 0.5, 0.5), row(to_string(Learner::kSubdominance), 0, 0.2, 0.9, 0.02)};
}
bool holds(const std::vector<Claim>& claims, const std::string& name) {
  for (const auto& c : claims)
    if (c.name == name) return c.holds;
  ADD_FAILURE() << "no claim " << name;
  return false;
}
}  // namespace

TEST(Table2Claims, HandMadeTables) {
  std::vector<PolicyRow> t = hand_table();
  auto c = table2_claims(t, FeatureScale::kRaw, "share");
  ASSERT_EQ(c.size(), 6u);
  EXPECT_TRUE(holds(c, "psd-min-above-baselines"));      // .05 > BC's .01 > 0
  EXPECT_FALSE(holds(c, "psd-avg-above-baselines"));     // InfoGAIL*'s .30 > .25
  EXPECT_TRUE(holds(c, "psd-strict-above-baselines"));   // .4 >= GAIL's .2
  EXPECT_TRUE(holds(c, "alpha-at-least-psd"));
  EXPECT_TRUE(holds(c, "psd-modes-in-proportion"));      // |.45 - .4| <= .1
  EXPECT_TRUE(holds(c, "subdominance-one-mode"));        // .02 < .1, min 0 < .05
  // the standardised scale reverses the strict rates: PSD .6 < BC's 1.0
  c = table2_claims(t, FeatureScale::kStandardized, "share");
  EXPECT_FALSE(holds(c, "psd-strict-above-baselines"));
  EXPECT_FALSE(holds(c, "alpha-at-least-psd"));          // .5 < .6
  // each claim flips when its number crosses
  t[5].pareto_min = 0;  // zero is not above zero
  EXPECT_FALSE(holds(table2_claims(t, FeatureScale::kRaw, "share"), "psd-min-above-baselines"));
  t = hand_table();
  t[4].pareto_avg = 0.25;  // a tie is "at least"
  EXPECT_TRUE(holds(table2_claims(t, FeatureScale::kRaw, "share"), "psd-avg-above-baselines"));
  t[5].mode_share = 0.55;  // .15 from the demonstrations
  EXPECT_FALSE(holds(table2_claims(t, FeatureScale::kRaw, "share"), "psd-modes-in-proportion"));
  t = hand_table();
  t[7].mode_share = 0.5;
  EXPECT_FALSE(holds(table2_claims(t, FeatureScale::kRaw, "share"), "subdominance-one-mode"));
  t = hand_table();
  t[6].pareto_avg = 0.2;
  EXPECT_FALSE(holds(table2_claims(t, FeatureScale::kRaw, "share"), "alpha-at-least-psd"));
  t.pop_back();  // no subdominance row
  EXPECT_THROW(table2_claims(t, FeatureScale::kRaw, "share"), InvalidArgument);
}

namespace {
// ten seeds of hand_table(), each cell moved by a seed's own noise of size `noise`
std::vector<std::vector<PolicyRow>> seeds_of(const std::function<void(std::vector<PolicyRow>&, int)>& edit, double noise = 0.005) {
  std::vector<std::vector<PolicyRow>> out;
  Rng rng(3);
  for (int s = 0; s < 10; ++s) {
    std::vector<PolicyRow> t = hand_table();
    for (PolicyRow& r : t) {
      r.pareto_min += noise * (rng.uniform() - 0.5);
      r.pareto_avg += noise * (rng.uniform() - 0.5);
      r.strict_rate += noise * (rng.uniform() - 0.5);
      r.mode_share += noise * (rng.uniform() - 0.5);
    }
    edit(t, s);
    out.push_back(t);
  }
  return out;
}
Verdict verdict_of(const std::vector<ClaimVerdict>& v, const std::string& name) {
  for (const auto& c : v)
    if (c.name == name) return c.verdict;
  ADD_FAILURE() << "no claim " << name;
  return Verdict::kUndecided;
}
}  // namespace

TEST(Table2Verdicts, IntervalsDecideAndTiesAreUndecided) {
  const auto none = [](std::vector<PolicyRow>&, int) {};
  auto v = table2_verdicts(seeds_of(none), FeatureScale::kRaw, "share");
  ASSERT_EQ(v.size(), 6u);
  // PSD's minimum .05 against BC's .01 and zero, every seed: above by more than the 0.01 margin
  EXPECT_EQ(verdict_of(v, "psd-min-above-baselines"), Verdict::kHolds);
  EXPECT_EQ(v[0].seeds, 10);
  EXPECT_EQ(v[0].competitor, "Behavior Cloning");  // the binding comparison: the closest baseline
  EXPECT_NEAR(v[0].estimate, 0.04, 0.005);
  EXPECT_LT(v[0].ci_low, v[0].estimate);
  EXPECT_GT(v[0].ci_high, v[0].estimate);
  // InfoGAIL*'s average .30 against PSD's .25: PSD is behind by more than the margin
  EXPECT_EQ(verdict_of(v, "psd-avg-above-baselines"), Verdict::kFails);
  EXPECT_EQ(v[1].competitor, "InfoGAIL*");
  EXPECT_EQ(verdict_of(v, "psd-strict-above-baselines"), Verdict::kHolds);
  EXPECT_EQ(verdict_of(v, "alpha-at-least-psd"), Verdict::kHolds);
  EXPECT_EQ(verdict_of(v, "psd-modes-in-proportion"), Verdict::kHolds);   // .45 vs .4: inside 0.1
  EXPECT_EQ(verdict_of(v, "subdominance-one-mode"), Verdict::kHolds);     // share .02, minimum 0 < .05
  EXPECT_EQ(v[1].ci_high < -0.01, true);  // the failing comparison's interval lies below minus the margin
  // a tie within the margin is not "above": PSD's minimum equal to BC's
  v = table2_verdicts(seeds_of([](std::vector<PolicyRow>& t, int) { t[5].pareto_min = t[1].pareto_min; }), FeatureScale::kRaw, "s");
  EXPECT_EQ(verdict_of(v, "psd-min-above-baselines"), Verdict::kUndecided);
  // "at least": a tie holds (non-inferiority within the margin)
  v = table2_verdicts(seeds_of([](std::vector<PolicyRow>& t, int) { t[4].pareto_avg = t[5].pareto_avg; }), FeatureScale::kRaw, "s");
  EXPECT_EQ(verdict_of(v, "psd-avg-above-baselines"), Verdict::kHolds);
  // one seed far off among ten (a bimodal cell) widens the interval: the mean alone would decide, the interval does not
  v = table2_verdicts(seeds_of([](std::vector<PolicyRow>& t, int s) { t[5].pareto_avg = s == 0 ? 0.9 : 0.22; }), FeatureScale::kRaw, "s");
  EXPECT_EQ(verdict_of(v, "psd-avg-above-baselines"), Verdict::kUndecided);
  // the mode share: .15 off is outside the 0.1 band with confidence; .1 off is undecided
  v = table2_verdicts(seeds_of([](std::vector<PolicyRow>& t, int) { t[5].mode_share = 0.6; }), FeatureScale::kRaw, "s");
  EXPECT_EQ(verdict_of(v, "psd-modes-in-proportion"), Verdict::kFails);
  v = table2_verdicts(seeds_of([](std::vector<PolicyRow>& t, int s) { t[5].mode_share = s % 2 ? 0.45 : 0.55; }), FeatureScale::kRaw,
                      "s");  // .1 off on the mean, an interval across the band's edge
  EXPECT_EQ(verdict_of(v, "psd-modes-in-proportion"), Verdict::kUndecided);
  // subdominance minimisation at a share of .5 keeps both modes: the claim fails
  v = table2_verdicts(seeds_of([](std::vector<PolicyRow>& t, int) { t[7].mode_share = 0.5; }), FeatureScale::kRaw, "s");
  EXPECT_EQ(verdict_of(v, "subdominance-one-mode"), Verdict::kFails);
  // the same tables, the same verdicts and intervals
  const auto a = table2_verdicts(seeds_of(none), FeatureScale::kRaw, "s"), b = table2_verdicts(seeds_of(none), FeatureScale::kRaw, "s");
  for (std::size_t c = 0; c < a.size(); ++c) EXPECT_EQ(a[c].ci_low, b[c].ci_low);
  EXPECT_NE(verdicts_csv(a).find("psd-avg-above-baselines,fails,"), std::string::npos);
  EXPECT_THROW(table2_verdicts({}, FeatureScale::kRaw, "s"), InvalidArgument);
  // below 5 seeds nothing is decided (docs/statistics.md), though the estimates are given; at 5 the rule decides
  std::vector<std::vector<PolicyRow>> four = seeds_of(none), five;
  four.resize(4);
  five = seeds_of(none);
  five.resize(5);
  const auto v4 = table2_verdicts(four, FeatureScale::kRaw, "s");
  for (const auto& c : v4) EXPECT_EQ(c.verdict, Verdict::kUndecided) << c.name;
  EXPECT_EQ(v4[0].seeds, 4);
  EXPECT_NEAR(v4[0].estimate, 0.04, 0.01);
  EXPECT_EQ(verdict_of(table2_verdicts(five, FeatureScale::kRaw, "s"), "psd-min-above-baselines"), Verdict::kHolds);
  EXPECT_EQ(verdict_of(table2_verdicts({seeds_of(none)[0]}, FeatureScale::kRaw, "s"), "psd-avg-above-baselines"), Verdict::kUndecided);
}

TEST(UnitCache, ReusesAUnitAndRecomputesWhenItsKeyChanges) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_unit_cache_test").string();
  std::filesystem::remove_all(dir);
  int computed = 0;
  const auto unit = [&] {
    ++computed;
    return std::string("bytes\0with a zero", 17);
  };
  const UnitCache cache{dir, "build one", false};
  UnitCacheCounts counts;
  EXPECT_EQ(cached_unit(cache, "key a", unit, &counts), std::string("bytes\0with a zero", 17));
  EXPECT_EQ(cached_unit(cache, "key a", unit, &counts), std::string("bytes\0with a zero", 17));
  EXPECT_EQ(computed, 1);
  EXPECT_EQ(counts.computed, 1);
  EXPECT_EQ(counts.reused, 1);
  cached_unit(cache, "key b", unit);
  EXPECT_EQ(computed, 2);
  cached_unit(UnitCache{"", "build one", false}, "key a", unit);  // no folder: no cache
  EXPECT_EQ(computed, 3);
}

TEST(UnitCache, AnotherBuildsUnitIsRecomputedUnlessReuseIsAsked) {
  const auto dir = (std::filesystem::temp_directory_path() / "psd_unit_cache_builds").string();
  std::filesystem::remove_all(dir);
  int computed = 0;
  const auto unit = [&] { return "unit " + std::to_string(++computed); };
  EXPECT_EQ(cached_unit(UnitCache{dir, "old code", false}, "key", unit), "unit 1");
  // edited code: the stored unit is not read, but computed again and replaced
  UnitCacheCounts counts;
  EXPECT_EQ(cached_unit(UnitCache{dir, "new code", false}, "key", unit, &counts), "unit 2");
  EXPECT_EQ(counts.computed, 1);
  EXPECT_EQ(counts.reused + counts.reused_other_build, 0);
  EXPECT_EQ(cached_unit(UnitCache{dir, "new code", false}, "key", unit), "unit 2");
  // asked for: another build's unit is read, and counted apart
  EXPECT_EQ(cached_unit(UnitCache{dir, "third code", true}, "key", unit, &counts), "unit 2");
  EXPECT_EQ(counts.reused_other_build, 1);
  EXPECT_EQ(computed, 2);
  // a damaged file is computed again, never read
  const auto path = std::filesystem::directory_iterator(dir)->path();
  std::ofstream(path, std::ios::trunc) << "3\nkey";
  EXPECT_EQ(cached_unit(UnitCache{dir, "new code", true}, "key", unit), "unit 3");
}

TEST(UnitCache, KeysFollowTheInputsEachLearnerReads) {
  static const env::PointBot& bot = pointbot_environment();
  PolicyExperiment x;
  x.title = "Point Bot";
  x.variant = "goal";
  x.env = &bot;
  x.demos = read_demonstrations(bot, kShipped, "demos");
  x.withheld = read_demonstrations(bot, kShipped, "demos_withheld");
  PolicyExperimentOptions o = pointbot_options();
  o.extras = false;
  SeedPlan plan;
  plan.seed = 3;
  const auto row = [&](Learner l) -> const LearnerSpec& {
    for (const LearnerSpec& s : x.learners)
      if (s.name == to_string(l)) return s;
    throw std::logic_error(std::string("no row ") + to_string(l));
  };
  const LearnerSpec &psd = row(Learner::kPsd), &alpha = row(Learner::kPsdAlpha), &gail = row(Learner::kGail),
                    &bc = row(Learner::kBehaviorCloning);
  const auto keys = [&](const PolicyExperimentOptions& opt) {
    return std::vector<std::string>{unit_key(x, opt, plan, psd), unit_key(x, opt, plan, alpha), unit_key(x, opt, plan, gail),
                                    unit_key(x, opt, plan, bc)};
  };
  const auto base = keys(o);
  // an evaluation-only reading changes no unit
  PolicyExperimentOptions scoring = o;
  scoring.readings.set("scoring=training-loo");
  scoring.readings.set("theta-features=standardized");
  EXPECT_EQ(keys(scoring), base);
  // lambda changes the Algorithm 1 runs only
  PolicyExperimentOptions lambda = o;
  lambda.readings.set("lambda=reciprocal");
  auto k = keys(lambda);
  EXPECT_NE(k[0], base[0]);
  EXPECT_NE(k[1], base[1]);
  EXPECT_EQ(k[2], base[2]);
  EXPECT_EQ(k[3], base[3]);
  // alpha's selection changes PSD-alpha* only
  PolicyExperimentOptions selection = o;
  selection.readings.set("alpha-selection=uniform");
  k = keys(selection);
  EXPECT_EQ(k[0], base[0]);
  EXPECT_NE(k[1], base[1]);
  EXPECT_EQ(k[2], base[2]);
  // other demonstrations or another seed change every unit
  PolicyExperiment other = x;
  other.demos.trajectories[0].actions[0] += 1e-3f;
  EXPECT_NE(unit_key(other, o, plan, gail), base[2]);
  EXPECT_NE(unit_key(other, o, plan, bc), base[3]);
  SeedPlan next = plan;
  next.seed = 4;
  EXPECT_NE(unit_key(x, o, next, gail), base[2]);
  // a budget changes the learners that read it
  PolicyExperimentOptions budget = o;
  budget.gail_iterations = 7;
  k = keys(budget);
  EXPECT_EQ(k[0], base[0]);
  EXPECT_NE(k[2], base[2]);
}

}  // namespace psd::experiments
