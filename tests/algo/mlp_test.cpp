#include "psd/algo/common/mlp.hpp"

#include <gtest/gtest.h>

#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/core/error.hpp"

namespace psd::algo {

namespace {
MatrixF random_matrix(Rng& rng, int rows, int cols) {
  MatrixF m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = static_cast<float>(rng.normal());
  return m;
}
}  // namespace

TEST(Mlp, BackwardMatchesCentralDifferences) {
  // L = sum(G .* net(X)) for a fixed random G; dL/dparams by backward vs finite differences (in double via small nets)
  Rng rng(3);
  Mlp net({3, 5, 4, 2}, rng);
  const MatrixF x = random_matrix(rng, 7, 3), g = random_matrix(rng, 7, 2);
  MlpWorkspace ws;
  net.forward(x, ws);
  VectorF grad = VectorF::Zero(net.num_parameters());
  net.backward(g, ws, grad);
  auto loss = [&](const Mlp& m) { return static_cast<double>((m.predict(x).array() * g.array()).sum()); };
  const float h = 1e-2f;
  for (int p = 0; p < net.num_parameters(); ++p) {
    Mlp plus = net, minus = net;
    plus.parameters()[p] += h;
    minus.parameters()[p] -= h;
    const double numeric = (loss(plus) - loss(minus)) / (2 * h);
    EXPECT_NEAR(grad[p], numeric, 2e-3 * std::max(1.0, std::abs(numeric))) << "parameter " << p;
  }
}

TEST(Mlp, ReluBackwardAndInputGradientMatchCentralDifferences) {
  // L = sum(G .* net(X)): parameter and input gradients of a ReLU network
  Rng rng(13);
  Mlp net({4, 6, 5, 2}, rng, Activation::kRelu);
  const MatrixF x = random_matrix(rng, 5, 4), g = random_matrix(rng, 5, 2);
  MlpWorkspace ws;
  net.forward(x, ws);
  VectorF grad = VectorF::Zero(net.num_parameters());
  net.backward(g, ws, grad);
  net.forward(x, ws);
  MatrixF gx(5, 4);
  net.backward_input(g, ws, gx.data());
  auto loss = [&](const Mlp& m, const MatrixF& in) { return static_cast<double>((m.predict(in).array() * g.array()).sum()); };
  const float h = 1e-3f;
  for (int p = 0; p < net.num_parameters(); ++p) {
    Mlp plus = net, minus = net;
    plus.parameters()[p] += h;
    minus.parameters()[p] -= h;
    const double numeric = (loss(plus, x) - loss(minus, x)) / (2 * h);
    EXPECT_NEAR(grad[p], numeric, 2e-3 * std::max(1.0, std::abs(numeric))) << "parameter " << p;
  }
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j) {
      MatrixF plus = x, minus = x;
      plus(i, j) += h;
      minus(i, j) -= h;
      const double numeric = (loss(net, plus) - loss(net, minus)) / (2 * h);
      EXPECT_NEAR(gx(i, j), numeric, 2e-3 * std::max(1.0, std::abs(numeric))) << "input " << i << ", " << j;
    }
  // the activation is part of the file
  EXPECT_EQ(Mlp::from_json(net.to_json()).predict(x), net.predict(x));
  EXPECT_THROW(parse_activation("sigmoid"), InvalidArgument);
}

TEST(Mlp, JsonRoundTripAndErrors) {
  Rng rng(4);
  const Mlp net({2, 8, 1}, rng);
  const Mlp back = Mlp::from_json(net.to_json());
  EXPECT_EQ(net.parameters(), back.parameters());
  const MatrixF x = MatrixF::Constant(3, 2, 0.3f);
  EXPECT_EQ(net.predict(x), back.predict(x));
  EXPECT_THROW(Mlp::from_json("{\"format\": \"psd-gaussian-mlp-1\"}"), InvalidArgument);
  EXPECT_THROW(Mlp::from_json("{\"format\": \"psd-mlp-1\", \"layer_sizes\": [2, 1], \"weights\": [[1]], \"biases\": [[0]]}"),
               InvalidArgument);  // W must be 1 x 2
  EXPECT_THROW(net.predict(MatrixF::Zero(1, 3)), InvalidArgument);
}

TEST(GaussianMlp, LogProbsSumToTheWeightedLogProb) {
  Rng rng(5);
  const GaussianMlp p(3, 2, {16, 16}, rng, 0.7f);
  const MatrixF obs = random_matrix(rng, 9, 3), act = random_matrix(rng, 9, 2);
  VectorF lp;
  p.log_probs(obs, act, lp);
  ASSERT_EQ(lp.size(), 9);
  VectorF w(9);
  for (int i = 0; i < 9; ++i) w[i] = 0.1f * static_cast<float>(i + 1);
  EXPECT_NEAR(w.dot(lp), p.weighted_log_prob(obs, act, w, nullptr), 1e-4);
  // a single row by hand: N(a; mu, sigma^2) with sigma = 0.7 in both dimensions
  const MatrixF mu = p.mean(obs);
  double by_hand = 0;
  for (int k = 0; k < 2; ++k) {
    const double z = (act(0, k) - mu(0, k)) / 0.7;
    by_hand += -0.5 * z * z - std::log(0.7) - 0.5 * std::log(2 * M_PI);
  }
  EXPECT_NEAR(lp[0], by_hand, 1e-4);
}

}  // namespace psd::algo
