#include "psd/algo/common/gaussian_mlp.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "psd/algo/common/mlp.hpp"
#include "psd/algo/infogail_oracle.hpp"
#include "psd/algo/sac.hpp"
#include "psd/core/error.hpp"

namespace psd::algo {

// Found by the model fuzzer: a "format" that is not a string, or a file that
// is not an object, escaped the readers as nlohmann's type_error (exit 1, a
// library's message) instead of InvalidArgument naming the file kind.
TEST(ModelFiles, AFormatThatIsNotAStringIsRefusedAsInvalidArgument) {
  const std::vector<std::string> bad = {R"({"actIvation":"tanh","format":[[0.0003,-0.18]]})", R"({"format":3})", R"([1, 2])",
                                        R"("psd-gaussian-mlp-1")", R"({"format":null,"layer_sizes":[1,1]})"};
  for (const std::string& text : bad) {
    EXPECT_THROW(GaussianMlp::from_json(text), InvalidArgument) << text;
    EXPECT_THROW(SacActor::from_json(text), InvalidArgument) << text;
    EXPECT_THROW(Mlp::from_json(text), InvalidArgument) << text;
    EXPECT_THROW(ModeMixture::from_json(text), InvalidArgument) << text;
  }
}

// Found by the model fuzzer under UBSan: layer sizes whose parameter count
// overflows int (7 x 676588064 + ...) were multiplied in int; and a file that
// names a 10^8-unit layer with a few numbers had 400 MB allocated before its
// arrays were compared with the sizes. Both are refused first now.
TEST(ModelFiles, LayerSizesThatTheArraysDoNotHoldAreRefusedBeforeAnyAllocation) {
  for (const std::string sizes : {"[7,676588064,1]", "[1,100000000,1]", "[2147483647,2]"}) {
    const std::string text = R"({"format":"psd-mlp-1","layer_sizes":)" + sizes + R"(,"weights":[[0.1],[0.2]],"biases":[[0.1],[0.1]]})";
    EXPECT_THROW(Mlp::from_json(text), InvalidArgument) << sizes;
  }
  Rng rng(1);
  EXPECT_THROW(Mlp({65536, 65536, 1}, rng), InvalidArgument);  // 2^32 weights: more than an int counts
  // found next under UBSan: a layer size written as a float beyond int (nlohmann's get<int> casts it,
  // undefined behaviour); sizes must be JSON integers >= 1
  for (const std::string sizes : {"[7.7777e47,1]", "[2.5,1]", "[0,1]", "[-3,1]", "[\"2\",1]"}) {
    const std::string text = R"({"format":"psd-mlp-1","layer_sizes":)" + sizes + R"(,"weights":[[0.1]],"biases":[[0.1]]})";
    EXPECT_THROW(Mlp::from_json(text), InvalidArgument) << sizes;
  }
}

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

TEST(GaussianMlp, WeightedLogProbGradientMatchesCentralDifferences) {
  // sum_b w_b log pi(a_b | s_b) of the paper's 4 x 64 tanh policy: every
  // parameter's derivative (weights, biases, log std) by central differences in double
  Rng rng(5);
  GaussianMlp policy(4, 2, {64, 64, 64, 64}, rng, 0.7f);
  const int b = 37;
  MatrixF obs(b, 4), act(b, 2);
  VectorF w(b);
  for (int r = 0; r < b; ++r) {
    for (int c = 0; c < 4; ++c) obs(r, c) = static_cast<float>(2 * rng.uniform() - 1);
    for (int c = 0; c < 2; ++c) act(r, c) = static_cast<float>(rng.normal());
    w[r] = static_cast<float>(rng.normal());
  }
  VectorF grad = VectorF::Zero(policy.num_parameters());
  policy.weighted_log_prob(obs, act, w, &grad);
  // a random sample of parameters (all of the last layers and log std), h large enough for float
  const float h = 2e-3f;
  int checked = 0;
  for (int p = 0; p < policy.num_parameters(); p += (p > policy.num_parameters() - 200 ? 1 : 37)) {
    GaussianMlp plus = policy, minus = policy;
    plus.parameters()[p] += h;
    minus.parameters()[p] -= h;
    const double numeric = (plus.weighted_log_prob(obs, act, w, nullptr) - minus.weighted_log_prob(obs, act, w, nullptr)) / (2 * h);
    EXPECT_NEAR(grad[p], numeric, 5e-3 * std::max(1.0, std::abs(numeric))) << "parameter " << p;
    ++checked;
  }
  EXPECT_GT(checked, 400);
}

TEST(GaussianMlp, StateStdGradientMatchesCentralDifferences) {
  // the same check with the log std as a second head of the network
  Rng rng(6);
  GaussianMlp policy(3, 2, {16, 16}, rng, 0.7f, PolicyStd::kState);
  EXPECT_EQ(policy.layer_sizes().back(), 4);
  EXPECT_EQ(policy.action_size(), 2);
  const int b = 23;
  MatrixF obs(b, 3), act(b, 2);
  VectorF w(b);
  for (int r = 0; r < b; ++r) {
    for (int c = 0; c < 3; ++c) obs(r, c) = static_cast<float>(2 * rng.uniform() - 1);
    for (int c = 0; c < 2; ++c) act(r, c) = static_cast<float>(rng.normal());
    w[r] = static_cast<float>(rng.normal());
  }
  VectorF grad = VectorF::Zero(policy.num_parameters());
  const double total = policy.weighted_log_prob(obs, act, w, &grad);
  // the total is the weighted sum of log_probs, and both agree with the Gaussian density written out
  VectorF logp;
  policy.log_probs(obs, act, logp);
  const MatrixF mu = policy.mean(obs), ls = policy.log_stds(obs);
  double by_hand = 0;
  for (int r = 0; r < b; ++r) {
    double row = 0;
    for (int k = 0; k < 2; ++k) {
      const double z = (act(r, k) - mu(r, k)) / std::exp(static_cast<double>(ls(r, k)));
      row += -0.5 * z * z - ls(r, k) - 0.5 * std::log(2 * M_PI);
    }
    EXPECT_NEAR(logp[r], row, 1e-4 * std::max(1.0, std::abs(row)));
    by_hand += w[r] * row;
  }
  EXPECT_NEAR(total, by_hand, 1e-3 * std::max(1.0, std::abs(by_hand)));
  // the std depends on the observation
  EXPECT_NE(ls(0, 0), ls(1, 0));
  const float h = 2e-3f;
  for (int p = 0; p < policy.num_parameters(); ++p) {
    GaussianMlp plus = policy, minus = policy;
    plus.parameters()[p] += h;
    minus.parameters()[p] -= h;
    const double numeric = (plus.weighted_log_prob(obs, act, w, nullptr) - minus.weighted_log_prob(obs, act, w, nullptr)) / (2 * h);
    EXPECT_NEAR(grad[p], numeric, 5e-3 * std::max(1.0, std::abs(numeric))) << "parameter " << p;
  }
}

TEST(GaussianMlp, StateStdStartsAtTheInitialStdOnAverageAndRoundTrips) {
  Rng rng(2);
  GaussianMlp p(4, 2, {64, 64}, rng, 0.5f, PolicyStd::kState);
  MatrixF obs = MatrixF::Zero(1, 4);  // zero input: the hidden layers give tanh(0) = 0, so the heads give their biases
  EXPECT_NEAR(p.log_stds(obs)(0, 0), std::log(0.5f), 1e-6);
  EXPECT_NEAR(p.log_stds(obs)(0, 1), std::log(0.5f), 1e-6);
  EXPECT_THROW(p.log_std(), InvalidArgument);
  const GaussianMlp q = GaussianMlp::from_json(p.to_json());
  EXPECT_EQ(q.policy_std(), PolicyStd::kState);
  EXPECT_EQ(p.parameters(), q.parameters());
  float o[4] = {0.3f, -0.1f, 0.2f, 0.9f}, a[2], c[2];
  Rng r1(4), r2(4);
  p.sample(o, a, r1);
  q.sample(o, c, r2);
  EXPECT_EQ(a[0], c[0]);
  EXPECT_EQ(a[1], c[1]);
  // a state file with an odd output layer, or with a log_std beside it, is refused
  nlohmann::json j = nlohmann::json::parse(p.to_json());
  j["log_std"] = {0.0, 0.0};
  EXPECT_THROW(GaussianMlp::from_json(j.dump()), InvalidArgument);
  j.erase("log_std");
  j["std"] = "sometimes";
  EXPECT_THROW(GaussianMlp::from_json(j.dump()), InvalidArgument);
  // a global file reads as before
  Rng rng2(2);
  GaussianMlp g(4, 2, {8}, rng2);
  EXPECT_EQ(GaussianMlp::from_json(g.to_json()).policy_std(), PolicyStd::kGlobal);
}

TEST(GaussianMlp, RowwiseMeansAndStdsAreTheBatchedOnes) {
  Rng rng(8);
  GaussianMlp p(3, 2, {16, 16}, rng, 0.5f, PolicyStd::kState);
  MatrixF obs(5, 3);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 3; ++c) obs(r, c) = static_cast<float>(rng.normal());
  MatrixF mean, stdev;
  MlpWorkspace ws;
  p.mean_std_into(obs, mean, stdev, ws);
  const MatrixF mu = p.mean(obs), ls = p.log_stds(obs);
  for (int r = 0; r < 5; ++r)
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(mean(r, k), mu(r, k), 1e-5);
      EXPECT_NEAR(std::log(stdev(r, k)), ls(r, k), 1e-5);
    }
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
