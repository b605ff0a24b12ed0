#include "psd/core/sample_set.hpp"

#include <gtest/gtest.h>

#include "psd/core/error.hpp"

namespace psd {

TEST(SampleSet, NormalisesWeightsAndNamesFeatures) {
  Matrix f(2, 2);
  f << 1, 2, 3, 4;
  Vector w(2);
  w << 1, 3;
  SampleSet s(f, w);
  EXPECT_DOUBLE_EQ(s.weights()[0], 0.25);
  EXPECT_DOUBLE_EQ(s.weights()[1], 0.75);
  EXPECT_EQ(s.names(), (std::vector<std::string>{"f0", "f1"}));
  SampleSet uniform(f);
  EXPECT_DOUBLE_EQ(uniform.weights()[1], 0.5);
}

TEST(SampleSet, RejectsBadContracts) {
  Matrix f(2, 1);
  f << 1, 2;
  EXPECT_THROW(SampleSet(Matrix(0, 1)), InvalidArgument);
  EXPECT_THROW(SampleSet(Matrix(2, 0)), InvalidArgument);
  EXPECT_THROW(SampleSet(f, Vector::Constant(2, -1.0)), InvalidArgument);
  EXPECT_THROW(SampleSet(f, Vector::Zero(2)), InvalidArgument);
  EXPECT_THROW(SampleSet(f, {}, {"a", "b"}), InvalidArgument);
  Matrix g(1, 2);
  g << 1, 2;
  EXPECT_THROW(SampleSet(g, {}, {"a", "a"}), InvalidArgument);
  Matrix bad(1, 1);
  bad << std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SampleSet{bad}, InvalidArgument);
}

TEST(SampleSet, ReorderedFollowsNamesAndSubsetRenormalises) {
  Matrix f(2, 2);
  f << 1, 2, 3, 4;
  SampleSet s(f, {}, {"x", "y"}, {"l0", "l1"});
  SampleSet r = s.reordered({"y", "x"});
  EXPECT_EQ(r.features()(1, 0), 4);
  EXPECT_EQ(r.features()(1, 1), 3);
  EXPECT_THROW(s.reordered({"x", "z"}), InvalidArgument);
  SampleSet sub = s.subset({1});
  EXPECT_EQ(sub.size(), 1);
  EXPECT_DOUBLE_EQ(sub.weights()[0], 1.0);
  EXPECT_EQ(sub.labels()[0], "l1");
}

TEST(SampleSet, ReorderedKeepsTheWeightsBitForBit) {
  // 10 000 uniform weights of 1/10 000 do not sum to exactly 1, so normalising
  // them again would move every weight by rounding (and the exact transport
  // of a reordered imitator would no longer see masses equal to the demos')
  const int n = 10000;
  const SampleSet s(Matrix::Ones(n, 2), {}, {"x", "y"});
  ASSERT_NE(s.weights().sum(), 1.0);
  for (const auto& names : {std::vector<std::string>{"y", "x"}, std::vector<std::string>{"x", "y"}}) {
    const SampleSet r = s.reordered(names);
    for (int i = 0; i < n; ++i) ASSERT_EQ(r.weights()[i], s.weights()[i]) << i;
  }
}

}  // namespace psd
