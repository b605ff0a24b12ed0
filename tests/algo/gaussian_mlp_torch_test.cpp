// The hand-written backward pass of GaussianMlp against libtorch's autograd.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>

#include "psd/algo/common/gaussian_mlp.hpp"

namespace psd::algo {

TEST(GaussianMlpTorch, WeightedLogProbAndGradientMatchAutograd) {
  torch::manual_seed(0);
  torch::set_num_threads(1);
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
  const double value = policy.weighted_log_prob(obs, act, w, &grad);

  // the same network in libtorch, parameters copied from the flat vector
  const auto& sizes = policy.layer_sizes();
  std::vector<torch::Tensor> weights, biases;
  int offset = 0;
  auto take = [&](int n, std::vector<int64_t> shape) {
    auto t = torch::from_blob(const_cast<float*>(policy.parameters().data()) + offset, {n}, torch::kFloat32)
                 .clone()
                 .reshape(shape)
                 .set_requires_grad(true);
    offset += n;
    return t;
  };
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    weights.push_back(take(sizes[l + 1] * sizes[l], {sizes[l + 1], sizes[l]}));
    biases.push_back(take(sizes[l + 1], {sizes[l + 1]}));
  }
  auto log_std = take(2, {2});
  auto x = torch::from_blob(obs.data(), {b, 4}, torch::kFloat32).clone();
  auto a = torch::from_blob(act.data(), {b, 2}, torch::kFloat32).clone();
  auto wt = torch::from_blob(w.data(), {b}, torch::kFloat32).clone();
  auto h = x;
  for (std::size_t l = 0; l < weights.size(); ++l) {
    h = torch::nn::functional::linear(h, weights[l], biases[l]);
    if (l + 1 < weights.size()) h = torch::tanh(h);
  }
  auto std_t = torch::exp(log_std);
  auto lp = (-0.5 * ((a - h) / std_t).pow(2) - log_std - 0.5 * std::log(2 * M_PI)).sum(1);
  auto total = (wt * lp).sum();
  total.backward();
  EXPECT_NEAR(value, total.item<float>(), 1e-3 * (1 + std::abs(value)));

  std::vector<float> torch_grad;
  for (std::size_t l = 0; l < weights.size(); ++l) {
    auto gw = weights[l].grad().contiguous();
    auto gb = biases[l].grad().contiguous();
    torch_grad.insert(torch_grad.end(), gw.data_ptr<float>(), gw.data_ptr<float>() + gw.numel());
    torch_grad.insert(torch_grad.end(), gb.data_ptr<float>(), gb.data_ptr<float>() + gb.numel());
  }
  auto gl = log_std.grad().contiguous();
  torch_grad.insert(torch_grad.end(), gl.data_ptr<float>(), gl.data_ptr<float>() + 2);
  ASSERT_EQ(static_cast<int>(torch_grad.size()), policy.num_parameters());
  double max_err = 0, max_abs = 0;
  for (int i = 0; i < policy.num_parameters(); ++i) {
    max_err = std::max(max_err, static_cast<double>(std::abs(grad[i] - torch_grad[i])));
    max_abs = std::max(max_abs, static_cast<double>(std::abs(torch_grad[i])));
  }
  EXPECT_LE(max_err, 1e-4 * (1 + max_abs)) << "max |grad| " << max_abs;
}

}  // namespace psd::algo
