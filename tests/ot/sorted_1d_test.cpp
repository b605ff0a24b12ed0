#include "psd/ot/sorted_1d.hpp"

#include <gtest/gtest.h>

#include "psd/ot/exact.hpp"
#include "test_util.hpp"

namespace psd::ot {

TEST(Sorted1d, HingeValueEqualsNetworkSimplex) {
  Rng rng(31);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 1 + static_cast<int>(rng.uniform_int(12)), m = 1 + static_cast<int>(rng.uniform_int(12));
    Vector x(n), y(m);
    for (int i = 0; i < n; ++i) x[i] = static_cast<double>(rng.uniform_int(6));
    for (int j = 0; j < m; ++j) y[j] = static_cast<double>(rng.uniform_int(6));
    const Vector a = test::random_weights(rng, n), b = test::random_weights(rng, m);
    Matrix c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c(i, j) = std::max(x[i] - y[j], 0.0);
    EXPECT_NEAR(sorted_hinge_ot(x, a, y, b), solve_exact(a, b, c).value, test::kTight) << "trial " << trial;
  }
}

TEST(Sorted1d, CouplingHasTheMarginalsAndIsMonotone) {
  Vector x(3), y(2), a(3), b(2);
  x << 3, 1, 2;
  y << 10, 0;
  a << 0.2, 0.3, 0.5;
  b << 0.6, 0.4;
  const auto coupling = sorted_coupling(x, a, y, b);
  Vector rows = Vector::Zero(3), cols = Vector::Zero(2);
  for (const auto& e : coupling) {
    rows[e.i] += e.mass;
    cols[e.j] += e.mass;
  }
  EXPECT_NEAR((rows - a).cwiseAbs().maxCoeff(), 0.0, 1e-15);
  EXPECT_NEAR((cols - b).cwiseAbs().maxCoeff(), 0.0, 1e-15);
  // lowest 0.4 of x (value 1 with 0.3, value 2 with 0.1) goes to y = 0
  EXPECT_EQ(coupling[0].i, 1);
  EXPECT_EQ(coupling[0].j, 1);
  EXPECT_NEAR(sorted_hinge_ot(x, a, y, b), 0.3 * 1 + 0.1 * 2, 1e-15);
}

}  // namespace psd::ot
