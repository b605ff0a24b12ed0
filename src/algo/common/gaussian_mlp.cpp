#include "psd/algo/common/gaussian_mlp.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "psd/core/error.hpp"

namespace psd::algo {

GaussianMlp::GaussianMlp(int observation_size, int action_size, std::vector<int> hidden, Rng& rng, float initial_std) {
  if (observation_size < 1 || action_size < 1) throw InvalidArgument("GaussianMlp: sizes must be >= 1");
  if (!(initial_std > 0)) throw InvalidArgument("GaussianMlp: initial_std must be > 0");
  sizes_.push_back(observation_size);
  for (int h : hidden) {
    if (h < 1) throw InvalidArgument("GaussianMlp: hidden sizes must be >= 1");
    sizes_.push_back(h);
  }
  sizes_.push_back(action_size);
  build_layout();
  params_ = VectorF::Zero(offset_log_std_ + action_size);
  for (const Layer& l : layers_) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(l.in));
    for (int i = 0; i < l.in * l.out; ++i) params_[l.offset_w + i] = static_cast<float>(bound * (2 * rng.uniform() - 1));
  }
  params_.tail(action_size).setConstant(std::log(initial_std));
}

void GaussianMlp::build_layout() {
  layers_.clear();
  int offset = 0;
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    const int in = sizes_[l], out = sizes_[l + 1];
    layers_.push_back({offset, offset + in * out, in, out});
    offset += in * out + out;
  }
  offset_log_std_ = offset;
}

Eigen::Map<const MatrixF> GaussianMlp::weight(int l) const {
  const Layer& L = layers_[l];
  return {params_.data() + L.offset_w, L.out, L.in};
}
Eigen::Map<const VectorF> GaussianMlp::bias(int l) const { return {params_.data() + layers_[l].offset_b, layers_[l].out}; }
Eigen::Map<const VectorF> GaussianMlp::log_std() const { return {params_.data() + offset_log_std_, action_size()}; }

Eigen::Map<MatrixF> GaussianMlp::forward(const Eigen::Ref<const MatrixF>& observations, MlpWorkspace& ws) const {
  const auto rows = observations.rows();
  const int last = static_cast<int>(layers_.size()) - 1;
  ws.activations.resize(layers_.size() + 1);
  auto buffer = [&](int l, int width) {
    auto& v = ws.activations[static_cast<std::size_t>(l)];
    if (v.size() < static_cast<std::size_t>(rows * width)) v.resize(static_cast<std::size_t>(rows * width));
    return Eigen::Map<MatrixF>(v.data(), rows, width);
  };
  buffer(0, observation_size()) = observations;
  for (int l = 0; l <= last; ++l) {
    const Layer& L = layers_[l];
    Eigen::Map<MatrixF> in(ws.activations[static_cast<std::size_t>(l)].data(), rows, L.in);
    Eigen::Map<MatrixF> out = buffer(l + 1, L.out);
    out.noalias() = in * weight(l).transpose();
    out.rowwise() += bias(l).transpose();
    if (l < last) out = out.array().tanh();
  }
  return {ws.activations.back().data(), rows, action_size()};
}

void GaussianMlp::mean_into(const Eigen::Ref<const MatrixF>& observations, MatrixF& out, MlpWorkspace& ws) const {
  out = forward(observations, ws);
}

MatrixF GaussianMlp::mean(const MatrixF& observations) const {
  MlpWorkspace ws;
  return forward(observations, ws);
}

double GaussianMlp::weighted_log_prob(const MatrixF& observations, const MatrixF& actions, const VectorF& weights,
                                      VectorF* gradient, MlpWorkspace* workspace) const {
  MlpWorkspace local;
  MlpWorkspace& ws = workspace ? *workspace : local;
  const int last = static_cast<int>(layers_.size()) - 1;
  const auto b = observations.rows();
  const int na = action_size();
  const Eigen::Map<MatrixF> mu = forward(observations, ws);
  const VectorF ls = log_std();
  const VectorF inv_var = (-2.0f * ls.array()).exp();
  // gradient of the log density with respect to the mean, per row: (a - mu) / sigma^2
  if (ws.grad_out.size() < static_cast<std::size_t>(b * na)) ws.grad_out.resize(static_cast<std::size_t>(b * na));
  Eigen::Map<MatrixF> g(ws.grad_out.data(), b, na);
  g = actions - mu;  // diff for now
  const double log_2pi = std::log(2 * std::numbers::pi);
  const Eigen::ArrayXf sq_norm = (g.array().square().rowwise() * inv_var.transpose().array()).rowwise().sum();
  const double total = weights.dot((-0.5f * sq_norm).matrix()) -
                       weights.sum() * (ls.cast<double>().sum() + 0.5 * log_2pi * na);
  if (!gradient) return total;
  VectorF& grad = *gradient;
  // d/d log_std_k = sum_r w_r ((a - mu)^2 / sigma^2 - 1)
  for (int k = 0; k < na; ++k)
    grad[offset_log_std_ + k] += weights.dot((g.col(k).array().square() * inv_var[k] - 1.0f).matrix());
  g = g.array().rowwise() * inv_var.transpose().array();
  g.array().colwise() *= weights.array();
  // back through the layers
  std::vector<float>* upstream = &ws.grad_out;
  for (int l = last; l >= 0; --l) {
    const Layer& L = layers_[l];
    Eigen::Map<MatrixF> gl(upstream->data(), b, L.out);
    Eigen::Map<MatrixF> in(ws.activations[static_cast<std::size_t>(l)].data(), b, L.in);
    Eigen::Map<MatrixF> gw(grad.data() + L.offset_w, L.out, L.in);
    Eigen::Map<VectorF> gb(grad.data() + L.offset_b, L.out);
    gw.noalias() += gl.transpose() * in;
    gb += gl.colwise().sum().transpose();
    if (l > 0) {
      std::vector<float>& next = upstream == &ws.grad_out ? ws.grad_hidden : ws.grad_out;
      if (next.size() < static_cast<std::size_t>(b * L.in)) next.resize(static_cast<std::size_t>(b * L.in));
      Eigen::Map<MatrixF> gh(next.data(), b, L.in);
      gh.noalias() = gl * weight(l);
      gh = gh.array() * (1.0f - in.array().square());
      upstream = &next;
    }
  }
  return total;
}

void GaussianMlp::mean_action(const float* observation, float* action) const {
  MatrixF obs = Eigen::Map<const MatrixF>(observation, 1, observation_size());
  const MatrixF mu = mean(obs);
  for (int k = 0; k < action_size(); ++k) action[k] = mu(0, k);
}

void GaussianMlp::sample(const float* observation, float* action, Rng& rng) const {
  mean_action(observation, action);
  const VectorF ls = log_std();
  for (int k = 0; k < action_size(); ++k) action[k] += std::exp(ls[k]) * static_cast<float>(rng.normal());
}

std::string GaussianMlp::to_json() const {
  nlohmann::json j;
  j["format"] = "psd-gaussian-mlp-1";
  j["layer_sizes"] = sizes_;
  j["activation"] = "tanh";
  nlohmann::json ws = nlohmann::json::array(), bs = nlohmann::json::array();
  for (const Layer& L : layers_) {
    ws.push_back(std::vector<float>(params_.data() + L.offset_w, params_.data() + L.offset_w + L.in * L.out));
    bs.push_back(std::vector<float>(params_.data() + L.offset_b, params_.data() + L.offset_b + L.out));
  }
  j["weights"] = ws;  // each row-major out x in, like torch.nn.Linear.weight
  j["biases"] = bs;
  j["log_std"] = std::vector<float>(params_.data() + offset_log_std_, params_.data() + params_.size());
  return j.dump();
}

GaussianMlp GaussianMlp::from_json(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InvalidArgument(std::string("policy file is not JSON: ") + e.what());
  }
  if (j.value("format", "") != "psd-gaussian-mlp-1") throw InvalidArgument("policy file: unknown format (want psd-gaussian-mlp-1)");
  GaussianMlp p;
  p.sizes_ = j.at("layer_sizes").get<std::vector<int>>();
  if (p.sizes_.size() < 2) throw InvalidArgument("policy file: layer_sizes needs at least 2 entries");
  p.build_layout();
  p.params_ = VectorF::Zero(p.offset_log_std_ + p.sizes_.back());
  const auto& ws = j.at("weights");
  const auto& bs = j.at("biases");
  if (ws.size() != p.layers_.size() || bs.size() != p.layers_.size()) throw InvalidArgument("policy file: wrong number of layers");
  for (std::size_t l = 0; l < p.layers_.size(); ++l) {
    const auto w = ws[l].get<std::vector<float>>();
    const auto b = bs[l].get<std::vector<float>>();
    const Layer& L = p.layers_[l];
    if (static_cast<int>(w.size()) != L.in * L.out || static_cast<int>(b.size()) != L.out)
      throw InvalidArgument("policy file: layer " + std::to_string(l) + " has the wrong size");
    std::copy(w.begin(), w.end(), p.params_.data() + L.offset_w);
    std::copy(b.begin(), b.end(), p.params_.data() + L.offset_b);
  }
  const auto ls = j.at("log_std").get<std::vector<float>>();
  if (static_cast<int>(ls.size()) != p.sizes_.back()) throw InvalidArgument("policy file: log_std has the wrong size");
  std::copy(ls.begin(), ls.end(), p.params_.data() + p.offset_log_std_);
  return p;
}

Adam::Adam(int size, double learning_rate, double beta1, double beta2, double epsilon)
    : m(VectorF::Zero(size)), v(VectorF::Zero(size)), lr_(learning_rate), beta1_(beta1), beta2_(beta2), eps_(epsilon) {
  if (!(learning_rate > 0)) throw InvalidArgument("Adam: learning rate must be > 0");
}

void Adam::step(VectorF& parameters, const VectorF& gradient) {
  ++t;
  const auto b1 = static_cast<float>(beta1_), b2 = static_cast<float>(beta2_);
  m = b1 * m + (1 - b1) * gradient;
  v = b2 * v + (1 - b2) * gradient.cwiseAbs2();
  const double c1 = 1 - std::pow(beta1_, static_cast<double>(t)), c2 = 1 - std::pow(beta2_, static_cast<double>(t));
  const auto step = static_cast<float>(lr_ / c1);
  parameters.array() -= step * m.array() / ((v.array() / static_cast<float>(c2)).sqrt() + static_cast<float>(eps_));
}

}  // namespace psd::algo
