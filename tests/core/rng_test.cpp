#include "psd/core/rng.hpp"

#include <gtest/gtest.h>
#include <string>
#include <vector>

#include "psd/core/error.hpp"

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

namespace psd {

TEST(Rng, StateRestoresTheStreamExactly) {
  Rng a(42);
  for (int i = 0; i < 500; ++i) a.normal();  // somewhere inside a block of the engine
  const std::string saved = a.state();
  std::vector<std::uint64_t> expected;
  for (int i = 0; i < 1000; ++i) expected.push_back(a.next_u64());
  Rng b(7);
  b.set_state(saved);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(b.next_u64(), expected[static_cast<std::size_t>(i)]) << "draw " << i;
}

TEST(Rng, SetStateRefusesWhatIsNotAStateAndKeepsItsOwn) {
  Rng a(3);
  const std::string good = a.state();
  const std::uint64_t next = Rng(3).next_u64();
  // too short, a word that is not a number, a position past the state, a word past 2^64, one word too many
  const std::string cut = good.substr(0, good.rfind(' '));
  const std::string past = cut + " 313";
  const std::string word = "x" + good.substr(good.find(' '));
  const std::string huge = "18446744073709551616" + good.substr(good.find(' '));
  for (const std::string& bad : {std::string(), cut, past, word, huge, good + " 1"}) {
    EXPECT_THROW(a.set_state(bad), InvalidArgument) << bad.substr(0, 40);
  }
  EXPECT_EQ(a.next_u64(), next);
}

}  // namespace psd

namespace psd {

TEST(Rng, UniformIsOpenAtBothEndsForTheExtremeEngineOutputs) {
  // the lowest and the highest 53-bit values the engine can give
  EXPECT_GT(Rng::open_unit_interval(0), 0.0);
  EXPECT_EQ(Rng::open_unit_interval(0), 0x1.0p-54);
  EXPECT_LT(Rng::open_unit_interval(~0ULL), 1.0);  // was exactly 1.0: log(1 - u) and Box-Muller's log(u2) edge
  EXPECT_EQ(Rng::open_unit_interval(~0ULL), 0x1.fffffffffffffp-1);
  // the low 11 bits are dropped; neighbours of the top stay below 1 and ordered
  EXPECT_EQ(Rng::open_unit_interval(~0ULL), Rng::open_unit_interval(~0ULL - 2047));
  EXPECT_LT(Rng::open_unit_interval(~0ULL - 2048), 1.0);
  EXPECT_LE(Rng::open_unit_interval(~0ULL - 2048), Rng::open_unit_interval(~0ULL));
}

}  // namespace psd
