#include "psd/algo/common/gaussian_mlp.hpp"

#include <gtest/gtest.h>

namespace psd::algo {

TEST(GaussianMlp, JsonRoundTripGivesIdenticalActions) {
  Rng rng(1);
  GaussianMlp p(4, 2, {64, 64, 64, 64}, rng);
  const GaussianMlp q = GaussianMlp::from_json(p.to_json());
  EXPECT_EQ(p.parameters(), q.parameters());
  float obs[4] = {0.1f, -0.2f, 0.3f, 0.05f}, a[2], b[2];
  Rng r1(9), r2(9);
  p.sample(obs, a, r1);
  q.sample(obs, b, r2);
  EXPECT_EQ(a[0], b[0]);
  EXPECT_EQ(a[1], b[1]);
  EXPECT_THROW(GaussianMlp::from_json("{\"format\": \"other\"}"), std::exception);
}

TEST(GaussianMlp, ReinforceStepMovesTheMeanTowardsLowCostActions) {
  // one-step toy task: cost = action, so REINFORCE on cost * log pi must lower the mean
  Rng rng(2);
  GaussianMlp p(1, 1, {8}, rng, 1.0f);
  Adam adam(p.num_parameters(), 1e-2);
  MatrixF obs = MatrixF::Constant(1, 1, 0.5f);
  const float before = p.mean(obs)(0, 0);
  for (int it = 0; it < 200; ++it) {
    MatrixF o = MatrixF::Constant(64, 1, 0.5f), a(64, 1);
    VectorF w(64);
    float act;
    for (int i = 0; i < 64; ++i) {
      p.sample(o.row(i).data(), &act, rng);
      a(i, 0) = act;
      w[i] = act;  // the cost of the sample
    }
    w.array() -= w.mean();  // baseline
    w /= 64.0f;
    VectorF g = VectorF::Zero(p.num_parameters());
    p.weighted_log_prob(o, a, w, &g);
    adam.step(p.parameters(), g);
  }
  EXPECT_LT(p.mean(obs)(0, 0), before - 0.5f);
}

}  // namespace psd::algo
