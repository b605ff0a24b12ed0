#include "psd/dominance/subdominance.hpp"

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
  const auto m = matched_subdominance(imitator, demos, Vector::Ones(2), 0.0, Sense::kCost);
  EXPECT_EQ(m.value, 0.0);
  // the compromise (8, 2) is better on average but cannot cover both modes
  Matrix mid(1, 2);
  mid << 8, 2;
  const auto c = matched_subdominance(SampleSet(mid), demos, Vector::Ones(2), 0.0, Sense::kCost);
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
    const auto dense = matched_subdominance(imit, demos, alpha, beta, sense);
    const auto sparse = matched_subdominance_sparse(imit, demos, alpha, beta, sense);
    EXPECT_EQ(sparse.value, dense.value) << "trial " << trial << " pivots " << sparse.iterations << " vs " << dense.match.iterations;
    EXPECT_LE(static_cast<int>(sparse.plan.mass.size()), n + m - 1);
    Matrix plan = Matrix::Zero(n, m);
    for (std::size_t e = 0; e < sparse.plan.mass.size(); ++e) plan(sparse.plan.rows[e], sparse.plan.cols[e]) = sparse.plan.mass[e];
    EXPECT_EQ(plan, dense.match.plan) << "trial " << trial;
    EXPECT_EQ(sparse.status, ot::Status::kOptimal);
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
    EXPECT_EQ(sparse.row_dual, dense.match.row_dual) << "trial " << trial;
    EXPECT_EQ(sparse.col_dual, dense.match.col_dual) << "trial " << trial;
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

}  // namespace psd::dominance
