#include "psd/algo/common/gaussian_mlp.hpp"

#include "model_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "psd/core/error.hpp"

namespace psd::algo {

GaussianMlp::GaussianMlp(int observation_size, int action_size, std::vector<int> hidden, Rng& rng, float initial_std) {
  if (observation_size < 1 || action_size < 1) throw InvalidArgument("GaussianMlp: sizes must be >= 1");
  if (!(initial_std > 0)) throw InvalidArgument("GaussianMlp: initial_std must be > 0");
  std::vector<int> sizes{observation_size};
  for (int h : hidden) {
    if (h < 1) throw InvalidArgument("GaussianMlp: hidden sizes must be >= 1");
    sizes.push_back(h);
  }
  sizes.push_back(action_size);
  mean_net_ = DenseLayers(std::move(sizes));
  offset_log_std_ = mean_net_.num_parameters();
  params_ = VectorF::Zero(offset_log_std_ + action_size);
  mean_net_.initialise(params_.data(), rng);
  params_.tail(action_size).setConstant(std::log(initial_std));
}

Eigen::Map<const VectorF> GaussianMlp::log_std() const { return {params_.data() + offset_log_std_, action_size()}; }

void GaussianMlp::mean_into(const Eigen::Ref<const MatrixF>& observations, MatrixF& out, MlpWorkspace& ws) const {
  if (out.rows() < observations.rows() || out.cols() != action_size()) out.resize(observations.rows(), action_size());
  mean_net_.forward_rowwise(params_.data(), observations, out.data(), ws);
}

MatrixF GaussianMlp::mean(const MatrixF& observations) const {
  MlpWorkspace ws;
  return mean_net_.forward(params_.data(), observations, ws);
}

namespace {
// sum_k (a_k - mu_k)^2 / sigma_k^2 per row, given diff = a - mu
Eigen::ArrayXf squared_norms(const Eigen::Map<MatrixF>& diff, const VectorF& inv_var) {
  return (diff.array().square().rowwise() * inv_var.transpose().array()).rowwise().sum();
}
}  // namespace

void GaussianMlp::log_probs(const MatrixF& observations, const MatrixF& actions, VectorF& out, MlpWorkspace* workspace) const {
  MlpWorkspace local;
  MlpWorkspace& ws = workspace ? *workspace : local;
  const auto b = observations.rows();
  const int na = action_size();
  const Eigen::Map<MatrixF> mu = mean_net_.forward(params_.data(), observations, ws);
  if (ws.grad_out.size() < static_cast<std::size_t>(b * na)) ws.grad_out.resize(static_cast<std::size_t>(b * na));
  Eigen::Map<MatrixF> diff(ws.grad_out.data(), b, na);
  diff = actions - mu;
  const VectorF ls = log_std();
  const VectorF inv_var = (-2.0f * ls.array()).exp();
  const auto constant = static_cast<float>(ls.cast<double>().sum() + 0.5 * std::log(2 * std::numbers::pi) * na);
  out = (-0.5f * squared_norms(diff, inv_var) - constant).matrix();
}

double GaussianMlp::weighted_log_prob(const MatrixF& observations, const MatrixF& actions, const VectorF& weights,
                                      VectorF* gradient, MlpWorkspace* workspace) const {
  MlpWorkspace local;
  MlpWorkspace& ws = workspace ? *workspace : local;
  const auto b = observations.rows();
  const int na = action_size();
  const Eigen::Map<MatrixF> mu = mean_net_.forward(params_.data(), observations, ws);
  const VectorF ls = log_std();
  const VectorF inv_var = (-2.0f * ls.array()).exp();
  // gradient of the log density with respect to the mean, per row: (a - mu) / sigma^2
  if (ws.grad_out.size() < static_cast<std::size_t>(b * na)) ws.grad_out.resize(static_cast<std::size_t>(b * na));
  Eigen::Map<MatrixF> g(ws.grad_out.data(), b, na);
  g = actions - mu;  // diff for now
  const double log_2pi = std::log(2 * std::numbers::pi);
  const double total = weights.dot((-0.5f * squared_norms(g, inv_var)).matrix()) -
                       weights.sum() * (ls.cast<double>().sum() + 0.5 * log_2pi * na);
  if (!gradient) return total;
  VectorF& grad = *gradient;
  // d/d log_std_k = sum_r w_r ((a - mu)^2 / sigma^2 - 1)
  for (int k = 0; k < na; ++k)
    grad[offset_log_std_ + k] += weights.dot((g.col(k).array().square() * inv_var[k] - 1.0f).matrix());
  g = g.array().rowwise() * inv_var.transpose().array();
  g.array().colwise() *= weights.array();
  mean_net_.backward(params_.data(), b, ws, grad.data());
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
  nlohmann::json j = layers_json("psd-gaussian-mlp-1", mean_net_, params_.data());
  j["log_std"] = std::vector<float>(params_.data() + offset_log_std_, params_.data() + params_.size());
  return j.dump();
}

GaussianMlp GaussianMlp::from_json(const std::string& text) {
  const nlohmann::json j = parse_model_json(text, "policy file", "psd-gaussian-mlp-1");
  GaussianMlp p;
  p.mean_net_ = read_layers(j, "policy file", p.params_);
  p.offset_log_std_ = p.mean_net_.num_parameters();
  try {
    const auto ls = j.at("log_std").get<std::vector<float>>();
    if (static_cast<int>(ls.size()) != p.action_size()) throw InvalidArgument("log_std has the wrong size");
    p.params_.conservativeResize(p.offset_log_std_ + p.action_size());
    std::copy(ls.begin(), ls.end(), p.params_.data() + p.offset_log_std_);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(std::string("policy file: ") + e.what());
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("policy file: ") + e.what());
  }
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
