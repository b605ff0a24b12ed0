#include "psd/algo/psd_policy_gradient.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/common/psd_signal.hpp"
#include "psd/env/pointbot_demonstrator.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/dominance/subdominance.hpp"
#include "test_util.hpp"

namespace psd::algo {

TEST(PsdSignal, HandWorkedMatching) {
  // 2 rollouts x 2 demos
  Matrix gamma(2, 2), cost(2, 2);
  gamma << 0.3, 0.1, 0.2, 0.4;
  cost << 1.0, 4.0, 3.0, 2.0;
  // eq. (10): cbar_0 = (0.3*1 + 0.2*3)/0.5 = 1.8, cbar_1 = (0.1*4 + 0.4*2)/0.5 = 2.4
  const Vector a10 = psd_signal(gamma, cost, PsdSignal::kDemoNormalization);
  EXPECT_NEAR(a10[0], 0.3 * (1 - 1.8) + 0.1 * (4 - 2.4), 1e-15);
  EXPECT_NEAR(a10[1], 0.2 * (3 - 1.8) + 0.4 * (2 - 2.4), 1e-15);
  EXPECT_NEAR(a10.sum(), 0.0, 1e-15);
  // eq. (11): best match of demo 0 is rollout 0, of demo 1 rollout 1
  const Vector a11 = psd_signal(gamma, cost, PsdSignal::kWeightedBestMatch);
  EXPECT_NEAR(a11[0], 0.3 * 1 + 0.1 * 4 - (0.3 * 1 + 0.2 * 3), 1e-15);
  EXPECT_NEAR(a11[1], 0.2 * 3 + 0.4 * 2 - (0.1 * 4 + 0.4 * 2), 1e-15);
}

TEST(PsdSignal, SubdominanceMinimisationIsTheBaselinedAverage) {
  // 3 rollouts x 2 demonstrations with the independent coupling gamma = a b^T
  Matrix cost(3, 2);
  cost << 1.0, 3.0, 0.0, 2.0, 4.0, 4.0;
  Vector a = Vector::Constant(3, 1.0 / 3), b(2);
  b << 0.25, 0.75;
  const Matrix gamma = a * b.transpose();
  const Vector s = psd_signal(gamma, cost, PsdSignal::kAverageSubdominance);
  // averages over demos: 2.5, 1.5, 4.0; their mean 8/3
  EXPECT_NEAR(s[0], (2.5 - 8.0 / 3) / 3, 1e-15);
  EXPECT_NEAR(s[1], (1.5 - 8.0 / 3) / 3, 1e-15);
  EXPECT_NEAR(s[2], (4.0 - 8.0 / 3) / 3, 1e-15);
  EXPECT_EQ(parse_psd_signal("average-subdominance"), PsdSignal::kAverageSubdominance);
}

TEST(PsdSignal, OneStepIsCostThenQuadraticMatchThenSignal) {
  // lines 4-6 of Algorithm 1 on a batch of 3 rollouts x 2 demonstrations
  Matrix r(3, 2), d(2, 2);
  r << 0.5, 0.5, 1.5, 0.4, 5.0, 5.0;
  d << 1.0, 1.0, 2.0, 0.5;
  const SampleSet rollouts(r), demos(d);
  PsdStepOptions o;
  o.margin = 0.01;
  const PsdStep step = psd_step(rollouts, demos, o);
  EXPECT_EQ(step.cost, dominance::subdominance_matrix(rollouts, demos, Vector::Ones(2), 0.01, Sense::kCost));
  EXPECT_LE(step.match.marginal_error, 1e-9);
  EXPECT_EQ(step.signal, psd_signal(step.match.plan.dense(), step.cost, PsdSignal::kDemoNormalization));
  EXPECT_NEAR(step.signal.sum(), 0.0, 1e-15);
  Eigen::Index worst = 0;
  step.signal.maxCoeff(&worst);
  EXPECT_EQ(worst, 2);  // the rollout dominated by both demonstrations
  o.lambda = 0;
  EXPECT_THROW(psd_step(rollouts, demos, o), InvalidArgument);
}

TEST(PsdSignal, AlphaProjectionKeepsTheFloorAndTheSum) {
  Vector alpha(3);
  alpha << 0.9, 0.2, -0.3;
  const Vector p = project_alpha(alpha, 0.1);
  EXPECT_NEAR(p.sum(), 1.0, 1e-12);
  EXPECT_GE(p.minCoeff(), 0.1 - 1e-12);
  EXPECT_NEAR(p[2], 0.1, 1e-12);  // pushed onto the floor
  EXPECT_NEAR(p[0] - p[1], 0.7, 1e-12);  // the free coordinates shift together
  Vector inside(3);
  inside << 0.5, 0.3, 0.2;
  EXPECT_NEAR((project_alpha(inside, 0.1) - inside).norm(), 0.0, 1e-12);
}

TEST(PsdSignal, AlphaGradientIsTheSubgradientOfTheMatchedCost) {
  Matrix gamma(1, 1), f(1, 2), g(1, 2);
  gamma << 1.0;
  f << 3.0, 1.0;  // rollout
  g << 1.0, 2.0;  // demo
  Vector alpha(2), scale = Vector::Ones(2);
  alpha << 0.5, 0.5;
  // cost = [0.5 * 2 + b]_+ + [0.5 * (-1) + b]_+ : only feature 0 active
  const Vector grad =
      dominance::subdominance_gradient(SampleSet(f), SampleSet(g), dominance::Plan(gamma), alpha, 0.001, Sense::kCost, scale).alpha;
  EXPECT_DOUBLE_EQ(grad[0], 2.0);
  EXPECT_DOUBLE_EQ(grad[1], 0.0);
}

namespace {
// sum_ij gamma_ij subdom_{alpha, beta}(rollout_i, demo_j), cost sense
double matched_cost(const Matrix& gamma, const Matrix& f, const Matrix& g, const Vector& alpha, double beta) {
  double c = 0;
  for (Eigen::Index i = 0; i < f.rows(); ++i)
    for (Eigen::Index j = 0; j < g.rows(); ++j)
      for (Eigen::Index k = 0; k < f.cols(); ++k) c += gamma(i, j) * std::max(0.0, alpha[k] * (f(i, k) - g(j, k)) + beta);
  return c;
}
}  // namespace

TEST(PsdAlpha, OneAscentStepRaisesTheMatchedCostAtAFixedPlanAndDescentLowersIt) {
  // 3 rollouts x 2 demonstrations, 3 features; the imitator lags on feature 0 only
  // (Adam's first step has the gradient's sign in each coordinate, so the
  // other two must have a zero subgradient for the step to move alpha at all)
  Matrix f(3, 3), g(2, 3), gamma(3, 2);
  f << 5.0, 0.5, 0.5, 4.0, 0.2, 0.3, 6.0, 0.1, 0.4;
  g << 1.0, 1.5, 1.0, 2.0, 1.0, 2.0;
  gamma << 0.2, 0.1333333333, 0.1, 0.2333333333, 0.2, 0.1333333333;
  const Vector alpha = Vector::Constant(3, 1.0 / 3), scale = Vector::Ones(3);
  const double beta = 0.001, before = matched_cost(gamma, f, g, alpha, beta);
  const Vector grad =
      dominance::subdominance_gradient(SampleSet(f), SampleSet(g), dominance::Plan(gamma), alpha, beta, Sense::kCost, scale).alpha;
  Adam up(3, 0.05), down(3, 0.05);
  const Vector raised = step_alpha(alpha, grad, AlphaUpdate::kAscent, 0.1, up);
  const Vector lowered = step_alpha(alpha, grad, AlphaUpdate::kDescent, 0.1, down);
  EXPECT_GT(matched_cost(gamma, f, g, raised, beta), before + 1e-3);
  EXPECT_LT(matched_cost(gamma, f, g, lowered, beta), before - 1e-3);
  // ascent moves weight to the feature where the imitator lags (feature 0) and stays on the constraint set
  EXPECT_GT(raised[0], alpha[0]);
  EXPECT_LT(lowered[0], alpha[0]);
  for (const Vector* a : {&raised, &lowered}) {
    EXPECT_NEAR(a->sum(), 1.0, 1e-6);
    EXPECT_GE(a->minCoeff(), 0.1 - 1e-9);
  }
}

namespace {
struct Fixture {
  env::PointBot bot;
  std::vector<env::Trajectory> demos;
  SampleSet demo_set;
  GaussianMlp init;
};
Fixture make_fixture() {
  env::PointBot bot;
  std::vector<env::Trajectory> demos;
  for (auto& d : env::pointbot_demonstrations(bot, 7, false)) demos.push_back(d.trajectory);
  SampleSet set = env::feature_set(bot, demos);
  BehaviorCloningOptions bc;
  bc.iterations = 300;
  GaussianMlp init = behavior_cloning(demos, 4, 2, bc).policy;
  return {bot, demos, set, init};
}
}  // namespace

TEST(PsdTrainer, SmokeRunLowersTheMatchedObjective) {
  const Fixture fx = make_fixture();
  PsdTrainerOptions o;
  o.iterations = 20;
  o.learning_rate = 1e-3;
  o.seed = 4;
  const PsdTrainResult r = train_psd(fx.bot, fx.demo_set, fx.init, o);
  ASSERT_EQ(r.log.size(), 20u);
  double first = 0, last = 0;
  for (int i = 0; i < 5; ++i) first += r.log[i].objective / 5;
  for (int i = 15; i < 20; ++i) last += r.log[i].objective / 5;
  EXPECT_LT(last, first);
  for (const auto& l : r.log) EXPECT_LE(l.marginal_error, 1e-8);  // the regularised matching has its marginals
  EXPECT_LE(r.best_objective, r.log.front().objective);
}

TEST(PsdTrainer, AnEnvironmentKnownByItsSpacesTakesTheRolloutsItIsHanded) {
  // an environment stepped elsewhere: its spaces and a rollout function give the run of the environment itself
  const Fixture fx = make_fixture();
  PsdTrainerOptions o;
  o.iterations = 5;
  o.seed = 4;
  int calls = 0;
  const RolloutFunction handed = [&](const GaussianMlp& p, const RolloutBatchOptions& ro) {
    ++calls;
    return collect_rollouts(fx.bot, p, ro);
  };
  const PsdTrainResult by_env = train_psd(fx.bot, fx.demo_set, fx.init, o);
  const PsdTrainResult by_spaces = train_psd(env::spaces_of(fx.bot), fx.demo_set, fx.init, o, {}, handed);
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(by_env.final_policy.parameters(), by_spaces.final_policy.parameters());
  EXPECT_THROW(train_psd(env::spaces_of(fx.bot), fx.demo_set, fx.init, o, {}, {}), InvalidArgument);  // nothing to step
  env::Spaces wrong = env::spaces_of(fx.bot);
  wrong.observation_size = 5;
  EXPECT_THROW(train_psd(wrong, fx.demo_set, fx.init, o, {}, handed), InvalidArgument);  // the policy does not fit
  wrong = env::spaces_of(fx.bot);
  wrong.feature_names.clear();
  EXPECT_THROW(train_psd(wrong, fx.demo_set, fx.init, o, {}, handed), InvalidArgument);
}

TEST(PsdTrainer, AlphaStarSelectsByTheObjectiveAtTheReferenceAlpha) {
  const Fixture fx = make_fixture();
  PsdTrainerOptions o;
  o.iterations = 8;
  o.learning_rate = 1e-3;
  o.learn_alpha = true;
  o.alpha_learning_rate = 0.05;  // alpha leaves the uniform start at once
  o.selection = ModelSelection::kReferenceAlpha;
  o.seed = 6;
  const PsdTrainResult r = train_psd(fx.bot, fx.demo_set, fx.init, o);
  ASSERT_EQ(r.log.size(), 8u);
  // alpha moved, so the selection objective (at uniform alpha) differs from the objective at alpha
  EXPECT_GT((r.log.back().alpha - Vector::Constant(3, 1.0 / 3)).norm(), 1e-3);
  EXPECT_NE(r.log.back().selection_objective, r.log.back().objective);
  EXPECT_EQ(r.log.front().selection_objective, r.log.front().objective);  // iteration 0 runs at the uniform alpha
  double lowest = INFINITY;
  int at = -1;
  for (const auto& l : r.log)
    if (l.selection_objective < lowest) lowest = l.selection_objective, at = l.iteration;
  EXPECT_EQ(r.best_objective, lowest);
  EXPECT_EQ(r.best_iteration, at);
}

TEST(PsdTrainer, ResumingFromACheckpointReproducesTheRun) {
  const Fixture fx = make_fixture();
  const auto ckpt = (std::filesystem::temp_directory_path() / "psd_trainer_ckpt.json").string();
  std::filesystem::remove(ckpt);
  PsdTrainerOptions o;
  o.iterations = 6;
  o.learning_rate = 1e-3;
  o.learn_alpha = true;
  o.seed = 5;
  const PsdTrainResult straight = train_psd(fx.bot, fx.demo_set, fx.init, o);
  PsdTrainerOptions first = o;
  first.iterations = 3;
  first.checkpoint_every = 3;
  first.checkpoint_path = ckpt;
  train_psd(fx.bot, fx.demo_set, fx.init, first);
  ASSERT_TRUE(std::filesystem::exists(ckpt));
  PsdTrainerOptions second = o;
  second.resume_from = ckpt;
  const PsdTrainResult resumed = train_psd(fx.bot, fx.demo_set, fx.init, second);
  // the log covers the whole run: the first three iterations come back from the checkpoint
  ASSERT_EQ(resumed.log.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(resumed.log[i].iteration, static_cast<int>(i));
    EXPECT_EQ(resumed.log[i].objective, straight.log[i].objective) << i;
    EXPECT_EQ(resumed.log[i].alpha, straight.log[i].alpha) << i;
  }
  EXPECT_EQ(resumed.final_policy.parameters(), straight.final_policy.parameters());
  EXPECT_EQ(resumed.best_objective, straight.best_objective);
}

TEST(PsdTrainer, ACheckpointWriteThatFailsHalfWayLeavesThePreviousCheckpoint) {
  const Fixture fx = make_fixture();
  const auto ckpt = (std::filesystem::temp_directory_path() / ("psd_trainer_fault_" + std::to_string(::getpid()) + ".json")).string();
  std::filesystem::remove(ckpt);
  PsdTrainerOptions o;
  o.iterations = 6;
  o.learning_rate = 1e-3;
  o.seed = 8;
  const PsdTrainResult straight = train_psd(fx.bot, fx.demo_set, fx.init, o);
  PsdTrainerOptions faulty = o;
  faulty.checkpoint_every = 2;
  faulty.checkpoint_path = ckpt;
  // after the checkpoint at iteration 2 is on disk, the disk "fills up": the
  // next checkpoint (iteration 4) fails part way through its file
  std::string good;
  std::unique_ptr<test::FileSizeLimit> full;
  const auto fill_disk = [&](const IterationLog& l, const GaussianMlp&) {
    if (l.iteration != 2) return IterationControl::kContinue;  // iteration 2 is the third; the checkpoint after two exists
    good = test::read_text(ckpt);
    full = std::make_unique<test::FileSizeLimit>(good.size() / 2);
    return IterationControl::kContinue;
  };
  EXPECT_THROW(train_psd(fx.bot, fx.demo_set, fx.init, faulty, fill_disk), OutputError);
  full.reset();
  ASSERT_FALSE(good.empty());
  EXPECT_EQ(test::read_text(ckpt), good) << "the failed write damaged the previous checkpoint";
  // and the run resumes from it to the same end as a run never stopped
  PsdTrainerOptions resume = o;
  resume.resume_from = ckpt;
  const PsdTrainResult resumed = train_psd(fx.bot, fx.demo_set, fx.init, resume);
  EXPECT_EQ(resumed.final_policy.parameters(), straight.final_policy.parameters());
  EXPECT_EQ(resumed.best_objective, straight.best_objective);
  std::filesystem::remove(ckpt);
}

TEST(PsdTrainer, ACallbackStopsTheRunWhereItAsksAndTheRunResumesFromThere) {
  const Fixture fx = make_fixture();
  const auto ckpt = (std::filesystem::temp_directory_path() / ("psd_trainer_stop_" + std::to_string(::getpid()) + ".json")).string();
  std::filesystem::remove(ckpt);
  PsdTrainerOptions o;
  o.iterations = 6;
  o.learning_rate = 1e-3;
  o.seed = 9;
  o.checkpoint_every = 100;  // no periodic checkpoint: the stop writes the only one
  const PsdTrainResult straight = train_psd(fx.bot, fx.demo_set, fx.init, o);
  PsdTrainerOptions stopped = o;
  stopped.checkpoint_path = ckpt;
  int calls = 0;
  const PsdTrainResult part = train_psd(fx.bot, fx.demo_set, fx.init, stopped, [&](const IterationLog& l, const GaussianMlp&) {
    ++calls;
    return l.iteration == 2 ? IterationControl::kStop : IterationControl::kContinue;
  });
  EXPECT_EQ(calls, 3);
  ASSERT_EQ(part.log.size(), 3u);
  EXPECT_EQ(part.log.back().objective, straight.log[2].objective);
  ASSERT_TRUE(std::filesystem::exists(ckpt)) << "a stopped run with a checkpoint path writes a checkpoint";
  PsdTrainerOptions resume = o;
  resume.resume_from = ckpt;
  const PsdTrainResult rest = train_psd(fx.bot, fx.demo_set, fx.init, resume);
  EXPECT_EQ(rest.log.size(), 6u);
  EXPECT_EQ(rest.final_policy.parameters(), straight.final_policy.parameters());
  std::filesystem::remove(ckpt);
}

TEST(PsdTrainer, ACheckpointThatDoesNotFitTheRunIsRefusedNamingTheFile) {
  const Fixture fx = make_fixture();
  const auto ckpt = (std::filesystem::temp_directory_path() / ("psd_trainer_misfit_" + std::to_string(::getpid()) + ".json")).string();
  PsdTrainerOptions o;
  o.iterations = 4;
  o.learning_rate = 1e-3;
  o.seed = 2;
  o.checkpoint_every = 4;
  o.checkpoint_path = ckpt;
  train_psd(fx.bot, fx.demo_set, fx.init, o);
  const nlohmann::json good = nlohmann::json::parse(test::read_text(ckpt));
  o.checkpoint_every = 0;
  o.resume_from = ckpt;
  const auto refused = [&](const nlohmann::json& j, int iterations, const std::string& words) {
    write_file_atomic(ckpt, j.dump());
    PsdTrainerOptions r = o;
    r.iterations = iterations;
    try {
      train_psd(fx.bot, fx.demo_set, fx.init, r);
      ADD_FAILURE() << "accepted: " << words;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(ckpt), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  // a run shorter than the checkpoint: before, it silently returned the longer run's policy
  refused(good, 3, "outside 0..3");
  nlohmann::json j = good;
  j["iteration"] = -2;  // before: iterations -2 and -1 ran with their own seeds
  refused(j, 4, "outside 0..4");
  j = good;
  j["log"].erase(j["log"].begin());
  refused(j, 4, "log has 3 iterations");
  j = good;
  j["alpha"].push_back(0.0);  // a fourth feature: before, read past alpha's end in the matching
  refused(j, 4, "alpha");
  j = good;
  j["policy"]["layer_sizes"][0] = 5;  // the same parameter count could hide another input size
  refused(j, 4, "policy");
  j = good;
  j["log"][0]["iteration"] = 1e300;  // a float where an integer belongs: an undefined cast before
  refused(j, 4, "iteration must be an integer");
  // a format that is not a string, a file that is not an object: before, nlohmann's type_error escaped
  refused(nlohmann::json{{"format", 3}}, 4, "not a psd-trainer-checkpoint-3 checkpoint");
  refused(nlohmann::json::array({1, 2}), 4, "not a psd-trainer-checkpoint-3 checkpoint");
  std::filesystem::remove(ckpt);
}

}  // namespace psd::algo
