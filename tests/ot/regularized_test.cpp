#include <gtest/gtest.h>

#include <cmath>

#include "ot/clp_reference.hpp"
#include "psd/ot/exact.hpp"
#include "psd/ot/one_sided.hpp"
#include "psd/ot/quadratic.hpp"
#include "psd/ot/sinkhorn.hpp"
#include "test_util.hpp"

namespace psd::ot {

namespace {
Matrix random_cost(Rng& rng, int n, int m) {
  Matrix c(n, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) c(i, j) = 3 * rng.uniform();
  return c;
}
double quadratic_objective(const Matrix& plan, const Matrix& c, double lambda) {
  return (plan.array() * c.array()).sum() + lambda * plan.squaredNorm();
}
// eq. (7)'s cost on uniform features in [0, 1)^3 (alpha = 1, margin beta):
// C_ij = sum_k [x_ik - y_jk + beta]_+, the instance family of the Sinkhorn
// and quadratic-matching benchmarks (bench/core_bench.cpp)
Matrix subdominance_cost(Rng& rng, int n, int m, double beta = 0) {
  Matrix x(n, 3), y(m, 3);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) x(i, k) = rng.uniform();
  for (int j = 0; j < m; ++j)
    for (int k = 0; k < 3; ++k) y(j, k) = rng.uniform();
  Matrix c(n, m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) c(i, j) = ((x.row(i) - y.row(j)).array() + beta).cwiseMax(0.0).sum();
  return c;
}
}  // namespace

TEST(QuadraticOT, MatchesClpQuadraticProgram) {
  Rng rng(21);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 2 + static_cast<int>(rng.uniform_int(7)), m = 2 + static_cast<int>(rng.uniform_int(7));
    const double lambda = trial % 3 == 0 ? 1e-3 : trial % 3 == 1 ? 0.1 : 10.0;
    const Matrix c = random_cost(rng, n, m);
    const Vector a = test::random_weights(rng, n), b = test::random_weights(rng, m);
    const TransportResult r = solve_quadratic(a, b, c, {.lambda = lambda});
    EXPECT_EQ(r.status, Status::kOptimal) << r.message;
    EXPECT_LE(r.marginal_error, 1e-9);
    const auto qp = test::clp_transport(a, b, c, lambda);
    ASSERT_TRUE(qp.optimal) << qp.status;
    EXPECT_NEAR(r.objective, qp.objective, test::kSolver) << "trial " << trial << " lambda " << lambda;
    EXPECT_NEAR(r.objective, quadratic_objective(r.plan, c, lambda), 1e-12);
  }
}

TEST(QuadraticOT, ApproachesExactOTAsLambdaShrinks) {
  Rng rng(22);
  const Matrix c = random_cost(rng, 8, 6);
  const Vector a = test::random_weights(rng, 8), b = test::random_weights(rng, 6);
  const double exact = solve_exact(a, b, c).value;
  const TransportResult r = solve_quadratic(a, b, c, {.lambda = 1e-6});
  EXPECT_NEAR(r.value, exact, 1e-5);
  // a plan whose marginals are off by e (in L1) can undercut the exact value
  // by at most max|C| * e: moving mass e repairs the marginals at cost <= max|C| e
  const double slack = c.cwiseAbs().maxCoeff() * (r.plan.rowwise().sum() - a).cwiseAbs().sum() +
                       c.cwiseAbs().maxCoeff() * (r.plan.colwise().sum().transpose() - b).cwiseAbs().sum();
  EXPECT_GE(r.value, exact - slack - 1e-12) << "marginal error " << r.marginal_error;
}

TEST(QuadraticOT, MatchesClpWithZeroWeightsAndTiedCosts) {
  // zero marginals (rows and columns that carry no mass) and integer costs
  // with many ties, on both sides of the Schur reduction (N > M and N < M)
  Rng rng(25);
  for (int trial = 0; trial < 24; ++trial) {
    const int n = 2 + static_cast<int>(rng.uniform_int(8)), m = 2 + static_cast<int>(rng.uniform_int(8));
    const double lambda = trial % 2 == 0 ? 1e-3 : 0.05;
    Matrix c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c(i, j) = std::floor(3 * rng.uniform());
    Vector a = test::random_weights(rng, n), b = test::random_weights(rng, m);
    a[0] = 0;
    a /= a.sum();
    b[m - 1] = 0;
    b /= b.sum();
    const TransportResult r = solve_quadratic(a, b, c, {.lambda = lambda});
    ASSERT_EQ(r.status, Status::kOptimal) << r.message;
    EXPECT_LE(r.marginal_error, 1e-10 * 2);
    EXPECT_EQ(r.plan.row(0).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(r.plan.col(m - 1).cwiseAbs().maxCoeff(), 0.0);
    const auto qp = test::clp_transport(a, b, c, lambda);
    ASSERT_TRUE(qp.optimal) << qp.status;
    EXPECT_NEAR(r.objective, qp.objective, test::kSolver) << "trial " << trial;
  }
}

// Algorithm 1's matchings (uniform weights, K = 3 subdominance costs,
// lambda = beta = 0.001) at the sizes of Point Bot, of 240 rollouts and of
// 1000 x 100: the plan is gamma = [f + g - C]_+ / (2 lambda) of the returned
// duals, its marginals hold to 1e-10, primal and dual objectives agree, and
// the objective lies between the exact transport value and that value plus
// the exact plan's regularisation (the exact plan is feasible).
TEST(QuadraticOT, CertifiedOnAlgorithm1Sizes) {
  Rng rng(26);
  const double lambda = 1e-3;
  for (const auto& [n, m] : {std::pair{30, 10}, {240, 30}, {1000, 100}, {10, 30}}) {
    const Matrix c = subdominance_cost(rng, n, m, 1e-3);
    const Vector a = Vector::Constant(n, 1.0 / n), b = Vector::Constant(m, 1.0 / m);
    const TransportResult r = solve_quadratic(a, b, c, {.lambda = lambda});
    ASSERT_EQ(r.status, Status::kOptimal) << n << "x" << m << ": " << r.message;
    EXPECT_LE(r.marginal_error, 1e-10);
    EXPECT_LT(r.iterations, 30) << n << "x" << m;
    double dual = a.dot(r.row_dual) + b.dot(r.col_dual);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) {
        const double s = r.row_dual[i] + r.col_dual[j] - c(i, j);
        EXPECT_NEAR(r.plan(i, j), std::max(s, 0.0) / (2 * lambda), 1e-9) << n << "x" << m << " entry " << i << "," << j;
        if (s > 0) dual -= s * s / (4 * lambda);
      }
    EXPECT_NEAR(r.objective, quadratic_objective(r.plan, c, lambda), 1e-12);
    EXPECT_NEAR(r.objective, dual, 1e-9) << n << "x" << m;
    const TransportResult exact = solve_exact(a, b, c);
    EXPECT_GE(r.objective, exact.value - 1e-9);
    EXPECT_LE(r.objective, exact.value + lambda * exact.plan.squaredNorm() + 1e-9);
  }
}

TEST(QuadraticOT, TransposedProblemHasTheTransposedPlan) {
  Rng rng(27);
  const Matrix c = random_cost(rng, 7, 19);
  const Vector a = test::random_weights(rng, 7), b = test::random_weights(rng, 19);
  for (const double lambda : {1e-3, 1.0}) {
    const TransportResult r = solve_quadratic(a, b, c, {.lambda = lambda});
    const TransportResult t = solve_quadratic(b, a, c.transpose(), {.lambda = lambda});
    ASSERT_EQ(r.status, Status::kOptimal);
    ASSERT_EQ(t.status, Status::kOptimal);
    EXPECT_LE((r.plan - t.plan.transpose()).cwiseAbs().maxCoeff(), 1e-8) << "lambda " << lambda;
    EXPECT_NEAR(r.objective, t.objective, 1e-10);
  }
}

TEST(SinkhornOT, AnIterationLimitBeforeTheTargetEpsilonIsNotConvergence) {
  // a loose tolerance is met in the first epsilon stage, and the limit ends
  // the solve there: the plan is of a larger epsilon than asked for
  Rng rng(24);
  const Matrix c = random_cost(rng, 12, 9);
  const Vector a = test::random_weights(rng, 12), b = test::random_weights(rng, 9);
  const TransportResult r = solve_sinkhorn(a, b, c, {.epsilon = 1e-3, .max_iterations = 10, .tolerance = 1.0});
  EXPECT_EQ(r.status, Status::kNotConverged);
  EXPECT_EQ(r.iterations, 10);
}

TEST(SinkhornOT, SatisfiesMarginalsAndApproachesExactOT) {
  Rng rng(23);
  const Matrix c = random_cost(rng, 10, 7);
  const Vector a = test::random_weights(rng, 10), b = test::random_weights(rng, 7);
  const double exact = solve_exact(a, b, c).value;
  const TransportResult coarse = solve_sinkhorn(a, b, c, {.epsilon = 0.1});
  const TransportResult fine = solve_sinkhorn(a, b, c, {.epsilon = 1e-3});
  for (const auto* r : {&coarse, &fine}) {
    EXPECT_EQ(r->status, Status::kOptimal);
    EXPECT_LE(r->marginal_error, 1e-8);
    EXPECT_GE(r->value, exact - 1e-7);  // marginals within 1e-8
  }
  EXPECT_LT(fine.value - exact, coarse.value - exact);
  EXPECT_NEAR(fine.value, exact, 1e-3 * std::log(70.0) + 1e-6);
}

// At eps = 1e-3 (a thousandth of the cost's range) Sinkhorn's rate is too
// slow for 1e-9, and Newton on the dual finishes. Whatever the path, the
// answer is certified from the output alone: the plan is the Gibbs plan of
// the returned duals and its marginals are within the tolerance, which
// makes it the unique entropic optimum. Zero-mass rows and columns included.
TEST(SinkhornOT, SmallEpsilonIsTheGibbsPlanOfItsDualsWithExactMarginals) {
  Rng rng(25);
  const int n = 300, m = 250;
  const Matrix c = subdominance_cost(rng, n, m);
  Vector a = Vector::Constant(n, 1.0), b = Vector::Constant(m, 1.0);
  a[7] = 0;
  b[11] = 0;
  a /= a.sum();
  b /= b.sum();
  const double eps = 1e-3;
  const TransportResult r = solve_sinkhorn(a, b, c, {.epsilon = eps, .tolerance = 1e-9});
  ASSERT_EQ(r.status, Status::kOptimal) << r.message;
  EXPECT_NE(r.message.find("Newton"), std::string::npos) << r.message;  // the path this test is for
  EXPECT_LE((r.plan.rowwise().sum() - a).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE((r.plan.colwise().sum().transpose() - b).cwiseAbs().maxCoeff(), 1e-9);
  double worst = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double gibbs = a[i] > 0 && b[j] > 0 ? std::exp((r.row_dual[i] + r.col_dual[j] - c(i, j)) / eps) : 0.0;
      worst = std::max(worst, std::abs(r.plan(i, j) - gibbs));
    }
  EXPECT_LE(worst, 1e-15);
  EXPECT_EQ(r.plan.row(7).sum(), 0.0);
  EXPECT_EQ(r.plan.col(11).sum(), 0.0);
  EXPECT_TRUE(std::isfinite(r.objective));
  // and close to exact OT: the entropic plan costs at most eps log(N M) more
  const double exact = solve_exact(a, b, c).value;
  EXPECT_GE(r.value, exact - 1e-9);
  EXPECT_LE(r.value, exact + eps * std::log(static_cast<double>(n) * m));
}

TEST(OneSidedOT, PlanRegularizerMatchesClp) {
  Rng rng(24);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 2 + trial % 5, m = 1 + trial % 4;
    const Matrix c = random_cost(rng, n, m);
    const Vector b = test::random_weights(rng, m);
    const double lambda = trial % 2 ? 0.05 : 1.0;
    const auto r = solve_one_sided(b, c, {.lambda = lambda, .regularizer = OneSidedRegularizer::kPlan});
    const auto qp = test::clp_transport(Vector(), b, c, lambda);
    ASSERT_TRUE(qp.optimal);
    EXPECT_NEAR(r.transport.objective, qp.objective, test::kSolver);
    EXPECT_LE(r.transport.marginal_error, 1e-14);
    EXPECT_NEAR(r.imitator.sum(), 1.0, 1e-12);
  }
}

TEST(OneSidedOT, MarginalRegularizerMatchesClpWithCertifiedGap) {
  Rng rng(25);
  for (int trial = 0; trial < 10; ++trial) {
    const int n = 2 + trial % 6, m = 1 + trial % 5;
    const Matrix c = random_cost(rng, n, m);
    const Vector b = test::random_weights(rng, m);
    const double lambda = trial % 2 ? 1e-3 : 0.5;
    const auto r = solve_one_sided(b, c, {.lambda = lambda});
    EXPECT_EQ(r.transport.status, Status::kOptimal) << r.transport.message;
    const auto qp = test::clp_transport(Vector(), b, c, lambda, /*marginal_regularizer=*/true);
    ASSERT_TRUE(qp.optimal);
    EXPECT_NEAR(r.transport.objective, qp.objective, test::kSolver) << "trial " << trial;
    EXPECT_GE(r.transport.objective, qp.objective - 1e-7);
    EXPECT_LE(r.transport.objective - qp.objective, r.optimality_gap + 1e-7);
    EXPECT_LE(r.transport.marginal_error, 1e-12);
  }
}

TEST(OneSidedOT, FistaRestartResetsTheMomentum) {
  double t = 1;
  EXPECT_EQ(fista_momentum(t, false), 0.0);  // the first step has no momentum
  for (int k = 0; k < 5; ++k) fista_momentum(t, false);
  const double before = t;
  EXPECT_GT(before, 3.0);
  // a restart: no extrapolation at all (the old code kept t and used (t - 1) / 1 > 2 here)
  EXPECT_EQ(fista_momentum(t, true), 0.0);
  EXPECT_EQ(t, 1.0);
  EXPECT_EQ(fista_momentum(t, false), 0.0);  // and momentum rebuilds from t = 1
  const double phi = (1 + std::sqrt(5.0)) / 2;
  EXPECT_DOUBLE_EQ(t, phi);
  EXPECT_DOUBLE_EQ(fista_momentum(t, false), (phi - 1) / ((1 + std::sqrt(1 + 4 * phi * phi)) / 2));
}

}  // namespace psd::ot
