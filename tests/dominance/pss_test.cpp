#include "psd/dominance/pss.hpp"

#include <gtest/gtest.h>

#include "psd/dominance/match.hpp"
#include "test_util.hpp"

namespace psd::dominance {

namespace {
// max of the one-theta objective over a dense grid of the faces of [0,1]^2
double grid_max_k2(const SampleSet& imit, const SampleSet& demos, Sense sense, int steps) {
  double best = 0;
  for (int face = 0; face < 2; ++face)
    for (int s = 0; s <= steps; ++s) {
      Vector theta(2);
      theta[face] = 1;
      theta[1 - face] = static_cast<double>(s) / steps;
      best = std::max(best, pss_objective(imit, demos, theta, sense));
    }
  return best;
}
}  // namespace

TEST(Pss, OneFeatureIsTheSortedHingeAtThetaOne) {
  Matrix demo(2, 1), imit(2, 1);
  demo << 1, 3;
  imit << 2, 2;
  const auto r = pluralistic_subdominance(SampleSet(imit), SampleSet(demo), Sense::kCost);
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.lower, 0.5);  // sorted pairs (2,1): 1 x 0.5, (2,3): 0
}

TEST(Pss, TwoFeaturesExactAgreesWithDenseGrid) {
  Rng rng(51);
  for (int trial = 0; trial < 25; ++trial) {
    const SampleSet imit = test::random_set(rng, 2 + trial % 7, 2, 8);
    const SampleSet demos = test::random_set(rng, 2 + trial % 5, 2, 8);
    const Sense sense = trial % 2 ? Sense::kReward : Sense::kCost;
    const auto r = pluralistic_subdominance(imit, demos, sense);
    ASSERT_TRUE(r.exact);
    const double grid = grid_max_k2(imit, demos, sense, 2000);
    EXPECT_GE(r.lower + 1e-12, grid) << "trial " << trial;  // no grid point beats the exact maximum
    EXPECT_LE(r.lower - grid, 0.01 * (1 + r.lower));          // and the grid gets close to it
    EXPECT_NEAR(pss_objective(imit, demos, r.theta, sense), r.lower, 1e-12);
  }
}

TEST(Pss, TwoFeatureMaximumCanBeInsideTheFace) {
  // a non-vertex maximiser: the objective is not convex in theta, so a
  // vertex-only search would understate it
  Rng rng(52);
  int interior = 0;
  for (int trial = 0; trial < 200 && interior == 0; ++trial) {
    const SampleSet imit = test::random_set(rng, 5, 2, 10), demos = test::random_set(rng, 5, 2, 10);
    const auto r = pluralistic_subdominance(imit, demos, Sense::kCost);
    double vertex = 0;
    for (Vector v : {Vector(Vector::Unit(2, 0)), Vector(Vector::Unit(2, 1)), Vector(Vector::Ones(2))})
      vertex = std::max(vertex, pss_objective(imit, demos, v, Sense::kCost));
    if (r.lower > vertex + 1e-9) ++interior;
  }
  EXPECT_GT(interior, 0);
}

namespace {
double grid_max_k3(const SampleSet& imit, const SampleSet& demos, int steps) {
  double grid = 0;
  for (int face = 0; face < 3; ++face)
    for (int s = 0; s <= steps; ++s)
      for (int t = 0; t <= steps; ++t) {
        Vector theta(3);
        theta[face] = 1;
        theta[(face + 1) % 3] = static_cast<double>(s) / steps;
        theta[(face + 2) % 3] = static_cast<double>(t) / steps;
        grid = std::max(grid, pss_objective(imit, demos, theta, Sense::kCost));
      }
  return grid;
}
}  // namespace

TEST(Pss, UpperStaysCertifiedWhenPruningUsesALooseTolerance) {
  // regions whose bound is within the tolerance of the lower bound are
  // pruned; their bounds used to be forgotten, so `upper` fell to `lower`
  Rng rng(61);
  for (int trial = 0; trial < 200; ++trial) {  // interior maximisers are rare (see above): many small trials
    const SampleSet imit = test::random_set(rng, 5, 3, 10), demos = test::random_set(rng, 5, 3, 10);
    const double grid = grid_max_k3(imit, demos, 12);
    for (double tolerance : {0.02, 0.1, 0.3}) {
      const auto r = pluralistic_subdominance(imit, demos, Sense::kCost,
                                              {.max_nodes = 400, .random_starts = 0, .tolerance = tolerance});
      EXPECT_LE(grid, r.upper + 1e-9) << "trial " << trial << " tolerance " << tolerance;
      EXPECT_LE(r.lower, r.upper + 1e-12);
    }
  }
}

TEST(Pss, ManyFeaturesWithoutRandomStartsStillHaveAFeasibleTheta) {
  // K > 12 skips the cube's vertices; with no random starts and a budget of
  // the faces alone, lower was -1 with an empty theta
  Rng rng(62);
  const SampleSet imit = test::random_set(rng, 6, 13, 5), demos = test::random_set(rng, 6, 13, 5);
  const auto r = pluralistic_subdominance(imit, demos, Sense::kCost, {.max_nodes = 1, .random_starts = 0});
  ASSERT_EQ(r.theta.size(), 13);
  EXPECT_GE(r.lower, 0.0);
  EXPECT_DOUBLE_EQ(r.lower, pss_objective(imit, demos, r.theta, Sense::kCost));
  EXPECT_LE(r.lower, r.upper + 1e-12);
}

TEST(Pss, ThreeFeatureBracketIsValid) {
  Rng rng(53);
  for (int trial = 0; trial < 6; ++trial) {
    const SampleSet imit = test::random_set(rng, 8, 3, 6), demos = test::random_set(rng, 8, 3, 6);
    const auto r = pluralistic_subdominance(imit, demos, Sense::kCost, {.max_nodes = 400});
    EXPECT_LE(r.lower, r.upper + 1e-12);
    // Lemma B.1: the bracket's upper end never exceeds matched subdominance (alpha 1, beta 0)
    const double matched = match(imit, demos, MatchOptions{MatchSolver::kExact, std::nullopt, {}, Vector::Ones(3), 0.0, Sense::kCost}).value;
    EXPECT_LE(r.upper, matched + 1e-9);
    // every grid point of the faces lies below the certified upper bound
    double grid = 0;
    for (int face = 0; face < 3; ++face)
      for (int s = 0; s <= 20; ++s)
        for (int t = 0; t <= 20; ++t) {
          Vector theta(3);
          theta[face] = 1;
          theta[(face + 1) % 3] = s / 20.0;
          theta[(face + 2) % 3] = t / 20.0;
          grid = std::max(grid, pss_objective(imit, demos, theta, Sense::kCost));
        }
    EXPECT_LE(grid, r.upper + 1e-9) << "trial " << trial;
    EXPECT_GE(r.lower, 0.0);
  }
}

}  // namespace psd::dominance

namespace psd::dominance {

TEST(Pss, ProgressCallbackSeesAValidShrinkingBracket) {
  Rng rng(54);
  const SampleSet imit = test::random_set(rng, 60, 3, 50), demos = test::random_set(rng, 60, 3, 50);
  std::vector<double> uppers;
  PssOptions options;
  options.max_nodes = 300;
  options.progress_every = 10;
  options.on_progress = [&](long, double lower, double upper) {
    EXPECT_LE(lower, upper + 1e-12);
    uppers.push_back(upper);
  };
  const auto r = pluralistic_subdominance(imit, demos, Sense::kCost, options);
  ASSERT_GT(r.nodes, 20);  // the instance needs a real search
  ASSERT_FALSE(uppers.empty());
  for (std::size_t i = 1; i < uppers.size(); ++i) EXPECT_LE(uppers[i], uppers[i - 1] + 1e-12);
  if (!uppers.empty()) {
    EXPECT_GE(uppers.back(), r.upper - 1e-12);
  }
}

}  // namespace psd::dominance

namespace psd::dominance {

namespace {
// the same samples with a zero K+1-th feature
SampleSet with_zero_feature(const SampleSet& s) {
  Matrix f(s.size(), s.num_features() + 1);
  f << s.features(), Vector::Zero(s.size());
  return SampleSet(f, s.weights());
}

SampleSet uniform_sample(Rng& rng, int n, int k) {
  Matrix f(n, k);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < k; ++c) f(i, c) = rng.uniform();
  return SampleSet(f);
}
}  // namespace

TEST(Pss, ThreeFeaturesWithAZeroThirdFeatureIsTheExactTwoFeatureValue) {
  // the third coordinate of theta changes nothing, so the branch and bound
  // must close on the value of the K = 2 breakpoint solver
  Rng rng(71);
  for (int trial = 0; trial < 20; ++trial) {
    const SampleSet imit = test::random_set(rng, 12, 2, 9), demos = test::random_set(rng, 10, 2, 9);
    const auto k2 = pluralistic_subdominance(imit, demos, Sense::kCost);
    ASSERT_TRUE(k2.exact);
    const auto k3 = pluralistic_subdominance(with_zero_feature(imit), with_zero_feature(demos), Sense::kCost);
    EXPECT_EQ(k3.method, "branch-and-bound");
    EXPECT_TRUE(k3.exact) << "trial " << trial << " [" << k3.lower << ", " << k3.upper << "]";
    EXPECT_NEAR(k3.lower, k2.lower, 1e-9 * (1 + k2.lower)) << "trial " << trial;
    EXPECT_LE(k3.lower, k2.lower + 1e-12);  // lower is a value of theta: never above the maximum
    EXPECT_GE(k3.upper, k2.lower - 1e-12);  // upper is certified: never below it
  }
}

TEST(Pss, ThreeFeatureExactValueIsTheMaximumOfADenseGrid) {
  // small inputs: the exact value is at least every grid point and at most a
  // little above the best one (the grid misses the exact maximiser by at
  // most its spacing times the Lipschitz constant)
  Rng rng(72);
  for (int trial = 0; trial < 30; ++trial) {
    const SampleSet imit = test::random_set(rng, 6, 3, 8), demos = test::random_set(rng, 5, 3, 8);
    const auto r = pluralistic_subdominance(imit, demos, Sense::kCost);
    ASSERT_TRUE(r.exact) << "trial " << trial;
    EXPECT_DOUBLE_EQ(r.lower, pss_objective(imit, demos, r.theta, Sense::kCost));
    const double grid = grid_max_k3(imit, demos, 40);
    EXPECT_GE(r.lower, grid - 1e-9 * (1 + grid)) << "trial " << trial;
    EXPECT_LE(r.upper - r.lower, 1e-9 * (1 + r.upper));
  }
}

TEST(Pss, BracketClosesAtTheSizesPeopleEvaluate) {
  // 100 x 100 samples, K = 3 and K = 4: exact within the default budget (the
  // box-bound-only search stopped at a gap of about 1e-7 after 2000 regions)
  Rng rng(73);
  for (int k : {3, 4}) {
    const SampleSet imit = uniform_sample(rng, 100, k), demos = uniform_sample(rng, 100, k);
    const auto r = pluralistic_subdominance(imit, demos, Sense::kCost);
    EXPECT_TRUE(r.exact) << "K = " << k << ": [" << r.lower << ", " << r.upper << "] after " << r.nodes << " regions";
    EXPECT_DOUBLE_EQ(r.lower, pss_objective(imit, demos, r.theta, Sense::kCost));
    // Lemma B.1: never above matched subdominance with alpha = 1, beta = 0
    EXPECT_LE(r.upper, match(imit, demos, MatchOptions{MatchSolver::kExact, std::nullopt, {}, Vector::Ones(k), 0.0, Sense::kCost}).value + 1e-9);
    // and no theta anywhere in the cube is above the certified value
    for (int t = 0; t < 2000; ++t) {
      Vector theta(k);
      for (int l = 0; l < k; ++l) theta[l] = rng.uniform();
      ASSERT_LE(pss_objective(imit, demos, theta, Sense::kCost), r.upper + 1e-12) << "K = " << k;
    }
  }
}

TEST(Pss, ManyFeaturesStayCheapAndValid) {
  // K = 14: 13 free coordinates per face, beyond the vertex enumeration; the
  // per-pair box bound keeps each region O(pairs K) and the bracket valid
  Rng rng(75);
  const SampleSet imit = uniform_sample(rng, 30, 14), demos = uniform_sample(rng, 30, 14);
  const auto r = pluralistic_subdominance(imit, demos, Sense::kCost, {.max_nodes = 3000});
  EXPECT_LE(r.lower, r.upper);
  EXPECT_DOUBLE_EQ(r.lower, pss_objective(imit, demos, r.theta, Sense::kCost));
  EXPECT_LE(r.upper, match(imit, demos, MatchOptions{MatchSolver::kExact, std::nullopt, {}, Vector::Ones(14), 0.0, Sense::kCost}).value + 1e-12);
  for (int t = 0; t < 500; ++t) {
    Vector theta(14);
    for (int l = 0; l < 14; ++l) theta[l] = rng.uniform();
    ASSERT_LE(pss_objective(imit, demos, theta, Sense::kCost), r.upper + 1e-12);
  }
}

TEST(Pss, BudgetRunsOutWithUpperCappedByLemmaB1) {
  // one region: the bracket is open, and its upper end is still no worse
  // than matched subdominance (Lemma B.1 on the whole cube)
  Rng rng(74);
  const SampleSet imit = uniform_sample(rng, 80, 3), demos = uniform_sample(rng, 80, 3);
  const auto r = pluralistic_subdominance(imit, demos, Sense::kCost, {.max_nodes = 1});
  EXPECT_FALSE(r.exact);
  EXPECT_LE(r.lower, r.upper);
  EXPECT_LE(r.upper, match(imit, demos, MatchOptions{MatchSolver::kExact, std::nullopt, {}, Vector::Ones(3), 0.0, Sense::kCost}).value + 1e-12);
  const auto full = pluralistic_subdominance(imit, demos, Sense::kCost);
  ASSERT_TRUE(full.exact);
  EXPECT_LE(r.lower, full.lower + 1e-12);
  EXPECT_GE(r.upper, full.upper - 1e-9);
}

}  // namespace psd::dominance
