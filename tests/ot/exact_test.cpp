#include "psd/ot/exact.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "ot/clp_reference.hpp"
#include "ot/network_simplex.hpp"
#include "psd/core/error.hpp"
#include "psd/core/interrupt.hpp"
#include "test_util.hpp"

namespace psd::ot {

namespace {
Matrix random_cost(Rng& rng, int n, int m, int levels) {
  Matrix c(n, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) c(i, j) = levels ? static_cast<double>(rng.uniform_int(levels)) : rng.uniform();
  return c;
}

// certificate: plan feasible, duals feasible, equal objectives, complementary slackness
void expect_certified(const TransportResult& r, const Vector& a, const Vector& b, const Matrix& c) {
  EXPECT_EQ(r.status, Status::kOptimal);
  EXPECT_LE(marginal_error(r.plan, a, b), 1e-12);
  EXPECT_GE(r.plan.minCoeff(), 0.0);
  const double dual = a.dot(r.row_dual) + b.dot(r.col_dual);
  EXPECT_NEAR(dual, r.value, 1e-10);
  for (Eigen::Index i = 0; i < c.rows(); ++i)
    for (Eigen::Index j = 0; j < c.cols(); ++j) {
      const double slack = c(i, j) - r.row_dual[i] - r.col_dual[j];
      EXPECT_GE(slack, -1e-10);
      if (r.plan(i, j) > 1e-12) {
        EXPECT_NEAR(slack, 0.0, 1e-10);
      }
    }
}
}  // namespace

TEST(ExactOT, MatchesBruteForceOverPermutations) {
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 6;
    const Matrix c = random_cost(rng, n, n, 4);  // many ties: degenerate bases
    const Vector a = Vector::Constant(n, 1.0 / n);
    const TransportResult r = solve_exact(a, a, c);
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e300;
    do {
      double s = 0;
      for (int i = 0; i < n; ++i) s += c(i, perm[i]);
      best = std::min(best, s / n);
    } while (std::next_permutation(perm.begin(), perm.end()));
    ASSERT_NEAR(r.value, best, test::kTight) << "trial " << trial;
    expect_certified(r, a, a, c);
  }
}

TEST(ExactOT, MatchesClpLinearProgramOnWeightedInstances) {
  Rng rng(12);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + static_cast<int>(rng.uniform_int(9)), m = 1 + static_cast<int>(rng.uniform_int(9));
    const Matrix c = random_cost(rng, n, m, trial % 2 ? 0 : 5);
    const Vector a = test::random_weights(rng, n), b = test::random_weights(rng, m);
    const TransportResult r = solve_exact(a, b, c);
    const auto lp = test::clp_transport(a, b, c, 0.0);
    ASSERT_TRUE(lp.optimal);
    EXPECT_NEAR(r.value, lp.objective, 1e-9) << "trial " << trial;
    expect_certified(r, a, b, c);
  }
}

TEST(ExactOT, DropsZeroWeightRowsAndColumns) {
  Matrix c(3, 2);
  c << 0, 5, 100, 100, 5, 0;
  Vector a(3), b(2);
  a << 0.5, 0.0, 0.5;
  b << 0.5, 0.5;
  const TransportResult r = solve_exact(a, b, c);
  EXPECT_NEAR(r.value, 0.0, 1e-15);
  EXPECT_EQ(r.plan.row(1).sum(), 0.0);
  expect_certified(r, a, b, c);
}

TEST(ExactOT, StridedViewOfACostGivesTheSameSolution) {
  // a block of a wider matrix: the solver reads it through MatrixRef (outer stride 2m) and must copy it once
  Rng rng(21);
  const int n = 20, m = 15;
  const Matrix wide = random_cost(rng, n, 2 * m, 0);
  const Matrix compact = wide.leftCols(m);
  const Vector a = test::random_weights(rng, n), b = test::random_weights(rng, m);
  const TransportResult from_block = solve_exact(a, b, wide.leftCols(m));
  const TransportResult from_copy = solve_exact(a, b, compact);
  EXPECT_EQ(from_block.value, from_copy.value);
  EXPECT_EQ(from_block.plan, from_copy.plan);
  expect_certified(from_block, a, b, compact);
}

TEST(ExactOT, LargerInstanceIsCertified) {
  Rng rng(13);
  const int n = 150, m = 120;
  const Matrix c = random_cost(rng, n, m, 0);
  const Vector a = test::random_weights(rng, n), b = test::random_weights(rng, m);
  expect_certified(solve_exact(a, b, c), a, b, c);
}

TEST(ExactOT, BatchSolvesEachProblemAsAloneWhateverTheWorkers) {
  // 700 problems of 6 x 4 (three chunks of the interrupt check), different weights and costs each
  Rng rng(31);
  const int count = 700, n = 6, m = 4;
  Matrix a(count, n), b(count, m), costs(count * n, m);
  for (int p = 0; p < count; ++p) {
    a.row(p) = test::random_weights(rng, n).transpose();
    b.row(p) = test::random_weights(rng, m).transpose();
    costs.middleRows(p * n, n) = random_cost(rng, n, m, p % 2 ? 3 : 0);  // ties in every other one
  }
  const std::vector<TransportResult> one = solve_exact_batch(a, b, costs, {}, 1);
  const std::vector<TransportResult> two = solve_exact_batch(a, b, costs, {}, 2);
  ASSERT_EQ(one.size(), static_cast<std::size_t>(count));
  ASSERT_EQ(two.size(), static_cast<std::size_t>(count));
  for (int p = 0; p < count; p += 7) {
    const Vector ap = a.row(p).transpose(), bp = b.row(p).transpose();
    const Matrix cp = costs.middleRows(p * n, n);
    const TransportResult alone = solve_exact(ap, bp, cp);
    EXPECT_EQ(one[p].plan, alone.plan) << "problem " << p;
    EXPECT_EQ(two[p].plan, alone.plan) << "problem " << p;
    EXPECT_EQ(two[p].value, alone.value);
    expect_certified(two[p], ap, bp, cp);
  }
}

TEST(ExactOT, BatchStopsWhenTheCallersInterruptCheckSaysSo) {
  // the calling thread is one of the workers and asks before each problem (psd/core/interrupt.hpp)
  Rng rng(32);
  const int count = 50, n = 20, m = 20;
  Matrix costs(count * n, m);
  for (int p = 0; p < count; ++p) costs.middleRows(p * n, n) = random_cost(rng, n, m, 0);
  const Matrix a = Matrix::Constant(count, n, 1.0 / n), b = Matrix::Constant(count, m, 1.0 / m);
  for (int jobs : {1, 2}) {
    ScopedInterruptCheck stop([] { return true; });
    EXPECT_THROW(solve_exact_batch(a, b, costs, {}, jobs), Interrupted) << jobs << " jobs";
  }
  EXPECT_EQ(solve_exact_batch(a, b, costs, {}, 2).size(), static_cast<std::size_t>(count));  // no check: all solved
}

TEST(ExactOT, BatchNamesTheProblemThatIsInvalid) {
  const Matrix a = Matrix::Constant(3, 2, 0.5), costs = Matrix::Zero(6, 2);
  Matrix b = Matrix::Constant(3, 2, 0.5);
  b(2, 0) = 0.9;  // problem 2's marginals differ
  try {
    solve_exact_batch(a, b, costs);
    FAIL() << "accepted unequal marginals";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("problem 2: "), std::string::npos) << e.what();
  }
  EXPECT_THROW(solve_exact_batch(a, b.topRows(2), costs), InvalidArgument);  // 3 problems in a, 2 in b
  EXPECT_THROW(solve_exact_batch(a, Matrix::Constant(3, 2, 0.5), costs.topRows(5)), InvalidArgument);
  EXPECT_THROW(solve_exact_batch(a, Matrix::Constant(3, 2, 0.5), costs, {}, -1), InvalidArgument);
  EXPECT_TRUE(solve_exact_batch(Matrix(0, 2), Matrix(0, 2), Matrix(0, 2)).empty());
}

TEST(ExactOT, PotentialRefreshesCountTowardsTheIterationLimit) {
  // with a negative eligibility tolerance every tree arc prices as eligible:
  // the refresh path used to loop without counting and never returned
  Rng rng(15);
  const Matrix c = random_cost(rng, 6, 5, 0);
  const Vector a = Vector::Constant(6, 1.0 / 6), b = Vector::Constant(5, 0.2);
  detail::TransportSimplex<detail::DenseCost> simplex(detail::DenseCost{c.data(), 5}, a.data(), b.data(), 6, 5,
                                                      detail::max_abs_cost(c.data(), 30));
  simplex.set_eligibility_tolerance(-1.0);
  const detail::SimplexStats stats = simplex.run(1000, 0);
  EXPECT_FALSE(stats.optimal);
  EXPECT_EQ(stats.pivots + stats.refreshes, 1000);
  EXPECT_GT(stats.refreshes, 0);
}

TEST(ExactOT, PivotLimitIsReportedNotThrown) {
  Rng rng(14);
  const Matrix c = random_cost(rng, 30, 30, 0);
  const Vector a = Vector::Constant(30, 1.0 / 30);
  const TransportResult r = solve_exact(a, a, c, {.max_iterations = 1});
  EXPECT_EQ(r.status, Status::kIterationLimit);
  EXPECT_LE(r.marginal_error, 1e-12);  // still a feasible plan
}

TEST(ExactOT, RejectsMismatchedInputs) {
  const Matrix c = Matrix::Zero(2, 2);
  Vector a(2), b(2);
  a << 0.5, 0.5;
  b << 0.7, 0.7;
  EXPECT_THROW(solve_exact(a, b, c), InvalidArgument);
  EXPECT_THROW(solve_exact(a, Vector::Constant(3, 1.0 / 3), c), InvalidArgument);
  b << -0.5, 1.5;
  EXPECT_THROW(solve_exact(a, b, c), InvalidArgument);
}

}  // namespace psd::ot
