#include "psd/dominance/subdominance.hpp"

#include "psd/dominance/match.hpp"
#include "psd/ot/exact.hpp"

#include <gtest/gtest.h>

#include "psd/core/error.hpp"
#include "test_util.hpp"

namespace psd::dominance {

TEST(Subdominance, HandComputedInBothSenses) {
  Vector x(2), y(2), alpha(2);
  x << 3, 1;  // imitator
  y << 2, 4;  // demonstration
  alpha << 1, 2;
  // cost: [1*(3-2)+0.5]_+ + [2*(1-4)+0.5]_+ = 1.5 + 0
  EXPECT_DOUBLE_EQ(subdominance(x, y, alpha, 0.5, Sense::kCost), 1.5);
  // reward: [1*(2-3)+0.5]_+ + [2*(4-1)+0.5]_+ = 0 + 6.5
  EXPECT_DOUBLE_EQ(subdominance(x, y, alpha, 0.5, Sense::kReward), 6.5);
  EXPECT_THROW(subdominance(x, y, Vector::Zero(2), 0.0, Sense::kCost), InvalidArgument);
  EXPECT_THROW(subdominance(x, y, alpha, -1.0, Sense::kCost), InvalidArgument);
}

TEST(MatchedSubdominance, FigureOneTwoModesIsZeroForTheMixture) {
  // demonstrations from two modes; the imitator improves each mode
  Matrix demo(4, 2), imit(2, 2);
  demo << 10, 1, 11, 0, 5, 4, 6, 3;
  imit << 9, 0, 5, 2;
  const SampleSet demos(demo), imitator(imit);
  const auto m = match(imitator, demos, {});
  EXPECT_EQ(m.value, 0.0);
  // the compromise (8, 2) is better on average but cannot cover both modes
  Matrix mid(1, 2);
  mid << 8, 2;
  const auto c = match(SampleSet(mid), demos, {});
  // pairs: (10,1):1 (11,0):2 (5,4):3 (6,3):2, each with mass 1/4
  EXPECT_DOUBLE_EQ(c.value, 2.0);
}

TEST(MatchedSubdominance, SparseSolveFromFeaturesEqualsTheDenseSolve) {
  // the same simplex on the same costs (priced from the features instead of
  // read from the matrix): the same value and plan, bit for bit
  Rng rng(71);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 5 + 7 * trial, m = 3 + 5 * trial, k = 1 + trial % 4;
    Matrix xf(n, k), yf(m, k);
    for (int i = 0; i < n; ++i)
      for (int f = 0; f < k; ++f) xf(i, f) = rng.uniform();
    for (int j = 0; j < m; ++j)
      for (int f = 0; f < k; ++f) yf(j, f) = rng.uniform();
    Vector wa = test::random_weights(rng, n), wb = test::random_weights(rng, m);
    if (trial % 3 == 0) wa[0] = 0, wb[m - 1] = 0;  // zero-weight rows and columns are dropped by both
    const SampleSet imit(xf, wa), demos(yf, wb);
    Vector alpha(k);
    for (int f = 0; f < k; ++f) alpha[f] = 0.5 + rng.uniform();
    const double beta = trial % 2 ? 0.05 : 0.0;
    const Sense sense = trial % 4 == 1 ? Sense::kReward : Sense::kCost;
    // the dense solve: the stored N x M cost to the network simplex
    const ot::TransportResult dense =
        ot::solve_exact(imit.weights(), demos.weights(), subdominance_matrix(imit, demos, alpha, beta, sense));
    // dominance::match's exact solver: costs priced from the features, the plan kept sparse
    const MatchResult sparse = match(imit, demos, MatchOptions{MatchSolver::kExact, std::nullopt, {}, alpha, beta, sense});
    EXPECT_EQ(sparse.value, dense.value) << "trial " << trial << " pivots " << sparse.iterations << " vs " << dense.iterations;
    ASSERT_TRUE(sparse.plan.is_sparse());
    EXPECT_LE(static_cast<int>(sparse.plan.entries().mass.size()), n + m - 1);
    EXPECT_EQ(sparse.plan.dense(), dense.plan) << "trial " << trial;
    EXPECT_EQ(sparse.status, ot::Status::kOptimal);
    // priced from the features instead of the dense copy (dense_cost_bytes 0): the same solve, bit for bit
    MatchOptions from_features{MatchSolver::kExact, std::nullopt, {}, alpha, beta, sense};
    from_features.dense_cost_bytes = 0;
    const MatchResult implicit = match(imit, demos, from_features);
    EXPECT_EQ(implicit.value, sparse.value);
    EXPECT_EQ(implicit.iterations, sparse.iterations);
    EXPECT_EQ(implicit.plan.entries().rows, sparse.plan.entries().rows);
    EXPECT_EQ(implicit.plan.entries().cols, sparse.plan.entries().cols);
    EXPECT_EQ(implicit.plan.entries().mass, sparse.plan.entries().mass);
    EXPECT_EQ(implicit.row_dual, sparse.row_dual);
    EXPECT_EQ(implicit.col_dual, sparse.col_dual);
    // the duals certify the value: a.f + b.g over the rows and columns with mass
    double dual = 0;
    for (int i = 0; i < n; ++i)
      if (wa[i] > 0) dual += imit.weights()[i] * sparse.row_dual[i];
    for (int j = 0; j < m; ++j)
      if (wb[j] > 0) dual += demos.weights()[j] * sparse.col_dual[j];
    EXPECT_NEAR(dual, sparse.value, 1e-10);
    // one definition of the duals, zero-weight rows and columns included: the
    // same numbers as the dense solve's (they were NaN here before), feasible
    // on every arc, and tight for the dropped ones (the largest feasible value)
    EXPECT_EQ(sparse.row_dual, dense.row_dual) << "trial " << trial;
    EXPECT_EQ(sparse.col_dual, dense.col_dual) << "trial " << trial;
    const Matrix cost = subdominance_matrix(imit, demos, alpha, beta, sense);
    for (int i = 0; i < n; ++i) {
      double slack = INFINITY;
      for (int j = 0; j < m; ++j) {
        EXPECT_LE(sparse.row_dual[i] + sparse.col_dual[j], cost(i, j) + 1e-12) << "trial " << trial;
        slack = std::min(slack, cost(i, j) - sparse.row_dual[i] - sparse.col_dual[j]);
      }
      if (wa[i] == 0) {
        EXPECT_NEAR(slack, 0.0, 1e-12) << "a dropped row's dual is not the largest feasible one";
      }
    }
    EXPECT_LE(sparse.marginal_error, 1e-12);
  }
}

// Eq. (7)'s subgradient over a fixed plan: central differences of
// sum_ij gamma_ij subdom(x_i, y_j) in every feature of both sets and in alpha,
// both senses, with and without a feature scale.
TEST(SubdominanceGradient, IsTheDerivativeOfTheCostOverAFixedPlan) {
  Rng rng(5);
  const int n = 4, m = 3, k = 3;
  Matrix x(n, k), y(m, k), gamma(n, m);
  for (int i = 0; i < n; ++i)
    for (int f = 0; f < k; ++f) x(i, f) = rng.uniform();
  for (int j = 0; j < m; ++j)
    for (int f = 0; f < k; ++f) y(j, f) = rng.uniform();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) gamma(i, j) = (i + j) % 3 == 0 ? 0.0 : rng.uniform();
  Vector alpha(k), scale(k);
  alpha << 0.7, 1.3, 0.4;
  scale << 1.0, 2.5, 0.5;
  const double beta = 0.05, h = 1e-6;
  for (const Sense sense : {Sense::kCost, Sense::kReward})
    for (const bool scaled : {false, true}) {
      const Vector s = scaled ? scale : Vector::Ones(k);
      // the cost with alpha_eff = alpha * s (the trainer's feature scale)
      const auto cost = [&](const Matrix& xi, const Matrix& yj, const Vector& a) {
        return (gamma.array() *
                subdominance_matrix(SampleSet(xi), SampleSet(yj), a.cwiseProduct(s), beta, sense).array())
            .sum();
      };
      const SubdominanceGradient g =
          subdominance_gradient(SampleSet(x), SampleSet(y), Plan(gamma), alpha, beta, sense, scaled ? scale : Vector());
      for (int f = 0; f < k; ++f) {
        Vector up = alpha, down = alpha;
        up[f] += h;
        down[f] -= h;
        EXPECT_NEAR(g.alpha[f], (cost(x, y, up) - cost(x, y, down)) / (2 * h), 1e-6) << "alpha " << f;
        for (int i = 0; i < n; ++i) {
          Matrix xu = x, xd = x;
          xu(i, f) += h;
          xd(i, f) -= h;
          EXPECT_NEAR(g.imitator(i, f), (cost(xu, y, alpha) - cost(xd, y, alpha)) / (2 * h), 1e-6) << i << "," << f;
        }
        for (int j = 0; j < m; ++j) {
          Matrix yu = y, yd = y;
          yu(j, f) += h;
          yd(j, f) -= h;
          EXPECT_NEAR(g.demos(j, f), (cost(x, yu, alpha) - cost(x, yd, alpha)) / (2 * h), 1e-6) << j << "," << f;
        }
      }
    }
  // a plan of another shape is refused
  EXPECT_THROW(subdominance_gradient(SampleSet(x), SampleSet(y), Plan(Matrix::Zero(2, 2)), alpha, beta, Sense::kCost),
               InvalidArgument);
}

TEST(Plan, SparseAndDenseFormsAgree) {
  const Plan sparse(2, 3, {{0, 1}, {2, 0}, {0.25, 0.75}});
  Matrix expected = Matrix::Zero(2, 3);
  expected(0, 2) = 0.25;
  expected(1, 0) = 0.75;
  EXPECT_TRUE(sparse.is_sparse());
  EXPECT_EQ(sparse.dense(), expected);
  const Plan dense(expected);
  EXPECT_FALSE(dense.is_sparse());
  const SparsePlan e = dense.entries();
  EXPECT_EQ(e.rows, (std::vector<int>{0, 1}));
  EXPECT_EQ(e.cols, (std::vector<int>{2, 0}));
  EXPECT_EQ(e.mass, (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(&dense.dense_storage(), &dense.dense_storage());
  EXPECT_THROW(sparse.dense_storage(), InvalidArgument);
  EXPECT_THROW(Plan(2, 3, {{2}, {0}, {1.0}}), InvalidArgument);  // a row outside the plan
}

}  // namespace psd::dominance
