#include "psd/core/rng.hpp"

#include <gtest/gtest.h>

namespace psd {

TEST(Rng, SameSeedSameNumbersAndChildStreamsDiffer) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
  Rng c = Rng::child(42, 0), d = Rng::child(42, 1);
  EXPECT_NE(c.next_u64(), d.next_u64());
}

TEST(Rng, UniformIsInOpenIntervalWithMeanHalf) {
  Rng r(1);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

TEST(Rng, DirichletOnesIsOnTheSimplexWithUniformMean) {
  Rng r(3);
  Vector mean = Vector::Zero(3);
  for (int i = 0; i < 20000; ++i) {
    const Vector x = r.dirichlet_ones(3);
    ASSERT_NEAR(x.sum(), 1.0, 1e-12);
    ASSERT_TRUE((x.array() >= 0).all());
    mean += x / 20000;
  }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mean[k], 1.0 / 3, 0.01);
}

}  // namespace psd
