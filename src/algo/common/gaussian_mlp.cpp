#include "psd/algo/common/gaussian_mlp.hpp"

#include "model_json.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "psd/core/error.hpp"

namespace psd::algo {

std::string to_string(PolicyStd s) { return s == PolicyStd::kState ? "state" : "global"; }

PolicyStd parse_policy_std(const std::string& text) {
  if (text == "global") return PolicyStd::kGlobal;
  if (text == "state") return PolicyStd::kState;
  throw InvalidArgument("policy std must be global or state, not '" + text + "'");
}

GaussianMlp::GaussianMlp(int observation_size, int action_size, std::vector<int> hidden, Rng& rng, float initial_std,
                         PolicyStd std) {
  if (observation_size < 1 || action_size < 1) throw InvalidArgument("GaussianMlp: sizes must be >= 1");
  if (!(initial_std > 0)) throw InvalidArgument("GaussianMlp: initial_std must be > 0");
  std::vector<int> sizes{observation_size};
  for (int h : hidden) {
    if (h < 1) throw InvalidArgument("GaussianMlp: hidden sizes must be >= 1");
    sizes.push_back(h);
  }
  std_ = std;
  action_size_ = action_size;
  sizes.push_back(std == PolicyStd::kState ? 2 * action_size : action_size);
  net_ = DenseLayers(std::move(sizes));
  offset_log_std_ = net_.num_parameters();
  if (std == PolicyStd::kGlobal) {
    params_ = VectorF::Zero(offset_log_std_ + action_size);
    net_.initialise(params_.data(), rng);
    params_.tail(action_size).setConstant(std::log(initial_std));
  } else {
    params_ = VectorF::Zero(offset_log_std_);
    net_.initialise(params_.data(), rng);
    auto weights = net_.weights(params_.data());
    auto biases = net_.biases(params_.data());
    std::fill(biases.back().begin() + action_size, biases.back().end(), std::log(initial_std));
    net_.assign(params_.data(), weights, biases);
  }
}

Eigen::Map<const VectorF> GaussianMlp::log_std() const {
  if (std_ == PolicyStd::kState)
    throw InvalidArgument("this policy's standard deviation depends on the observation (policy std 'state')");
  return {params_.data() + offset_log_std_, action_size()};
}

namespace {
// a state-dependent log std as the policy uses it
float clamp_log_std(float v) { return std::clamp(v, kMinLogStd, kMaxLogStd); }
}  // namespace

void GaussianMlp::mean_into(const Eigen::Ref<const MatrixF>& observations, MatrixF& out, MlpWorkspace& ws) const {
  if (out.rows() < observations.rows() || out.cols() != action_size()) out.resize(observations.rows(), action_size());
  if (std_ == PolicyStd::kGlobal) {
    net_.forward_rowwise(params_.data(), observations, out.data(), ws);
    return;
  }
  const int na = action_size();
  ws.head.resize(static_cast<std::size_t>(observations.rows() * 2 * na));
  net_.forward_rowwise(params_.data(), observations, ws.head.data(), ws);
  for (Eigen::Index r = 0; r < observations.rows(); ++r)
    for (int k = 0; k < na; ++k) out(r, k) = ws.head[static_cast<std::size_t>(r * 2 * na + k)];
}

void GaussianMlp::mean_std_into(const Eigen::Ref<const MatrixF>& observations, MatrixF& mean, MatrixF& std,
                                MlpWorkspace& ws) const {
  const int na = action_size();
  if (std.rows() < observations.rows() || std.cols() != na) std.resize(observations.rows(), na);
  mean_into(observations, mean, ws);
  if (std_ == PolicyStd::kGlobal) {
    const VectorF sigma = log_std().array().exp();
    for (Eigen::Index r = 0; r < observations.rows(); ++r) std.row(r) = sigma.transpose();
    return;
  }
  for (Eigen::Index r = 0; r < observations.rows(); ++r)  // ws.head holds this batch's outputs (mean_into)
    for (int k = 0; k < na; ++k) std(r, k) = std::exp(clamp_log_std(ws.head[static_cast<std::size_t>(r * 2 * na + na + k)]));
}

MatrixF GaussianMlp::mean(const MatrixF& observations) const {
  MlpWorkspace ws;
  const Eigen::Map<MatrixF> out = net_.forward(params_.data(), observations, ws);
  return out.leftCols(action_size());
}

MatrixF GaussianMlp::log_stds(const MatrixF& observations) const {
  if (std_ == PolicyStd::kGlobal) return log_std().transpose().replicate(observations.rows(), 1);
  MlpWorkspace ws;
  const Eigen::Map<MatrixF> out = net_.forward(params_.data(), observations, ws);
  return out.rightCols(action_size()).unaryExpr([](float v) { return clamp_log_std(v); });
}

namespace {
// sum_k (a_k - mu_k)^2 / sigma_k^2 per row, given diff = a - mu
Eigen::ArrayXf squared_norms(const Eigen::Map<MatrixF>& diff, const VectorF& inv_var) {
  return (diff.array().square().rowwise() * inv_var.transpose().array()).rowwise().sum();
}

// kState's log densities per row and, with weights, the gradient of their
// weighted sum with respect to the network's outputs (into grad_out, B x 2A)
Eigen::ArrayXd state_std_log_probs(const Eigen::Map<MatrixF>& out, const MatrixF& actions, int na, const VectorF* weights,
                                   float* grad_out) {
  const auto b = out.rows();
  const double half_log_2pi = 0.5 * std::log(2 * std::numbers::pi);
  Eigen::ArrayXd logp(b);
  for (Eigen::Index r = 0; r < b; ++r) {
    double sum = 0;
    for (int k = 0; k < na; ++k) {
      const float raw = out(r, na + k), ls = clamp_log_std(raw);
      const float inv_var = std::exp(-2.0f * ls), diff = actions(r, k) - out(r, k);
      const float z2 = diff * diff * inv_var;
      sum += -0.5 * static_cast<double>(z2) - static_cast<double>(ls) - half_log_2pi;
      if (grad_out) {
        const float w = (*weights)[r];
        grad_out[r * 2 * na + k] = w * diff * inv_var;
        grad_out[r * 2 * na + na + k] = (raw >= kMinLogStd && raw <= kMaxLogStd) ? w * (z2 - 1.0f) : 0.0f;
      }
    }
    logp[r] = sum;
  }
  return logp;
}
}  // namespace

void GaussianMlp::log_probs(const MatrixF& observations, const MatrixF& actions, VectorF& out, MlpWorkspace* workspace) const {
  MlpWorkspace local;
  MlpWorkspace& ws = workspace ? *workspace : local;
  const auto b = observations.rows();
  const int na = action_size();
  const Eigen::Map<MatrixF> mu = net_.forward(params_.data(), observations, ws);
  if (std_ == PolicyStd::kState) {
    out = state_std_log_probs(mu, actions, na, nullptr, nullptr).cast<float>().matrix();
    return;
  }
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
  const Eigen::Map<MatrixF> mu = net_.forward(params_.data(), observations, ws);
  if (std_ == PolicyStd::kState) {
    if (gradient && ws.grad_out.size() < static_cast<std::size_t>(b * 2 * na))
      ws.grad_out.resize(static_cast<std::size_t>(b * 2 * na));
    const Eigen::ArrayXd logp = state_std_log_probs(mu, actions, na, &weights, gradient ? ws.grad_out.data() : nullptr);
    const double total = weights.cast<double>().dot(logp.matrix());
    if (gradient) net_.backward(params_.data(), b, ws, gradient->data());
    return total;
  }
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
  net_.backward(params_.data(), b, ws, grad.data());
  return total;
}

void GaussianMlp::mean_action(const float* observation, float* action) const {
  MatrixF obs = Eigen::Map<const MatrixF>(observation, 1, observation_size());
  const MatrixF mu = mean(obs);
  for (int k = 0; k < action_size(); ++k) action[k] = mu(0, k);
}

void GaussianMlp::sample(const float* observation, float* action, Rng& rng) const {
  mean_action(observation, action);
  const MatrixF obs = Eigen::Map<const MatrixF>(observation, 1, observation_size());
  const VectorF ls = std_ == PolicyStd::kGlobal ? VectorF(log_std()) : VectorF(log_stds(obs).row(0).transpose());
  for (int k = 0; k < action_size(); ++k) action[k] += std::exp(ls[k]) * static_cast<float>(rng.normal());
}

std::string GaussianMlp::to_json() const {
  nlohmann::json j = layers_json("psd-gaussian-mlp-1", net_, params_.data());
  if (std_ == PolicyStd::kState)
    j["std"] = "state";
  else
    j["log_std"] = std::vector<float>(params_.data() + offset_log_std_, params_.data() + params_.size());
  return j.dump();
}

GaussianMlp GaussianMlp::from_json(const std::string& text) {
  const nlohmann::json j = parse_model_json(text, "policy file", "psd-gaussian-mlp-1");
  GaussianMlp p;
  p.net_ = read_layers(j, "policy file", p.params_);
  p.offset_log_std_ = p.net_.num_parameters();
  try {
    p.std_ = j.contains("std") ? parse_policy_std(j.at("std").get<std::string>()) : PolicyStd::kGlobal;
    if (p.std_ == PolicyStd::kState) {
      if (p.net_.output_size() % 2 != 0)
        throw InvalidArgument("a state-dependent std needs an even output layer (the means, then the log stds)");
      if (j.contains("log_std")) throw InvalidArgument("a policy with std 'state' has no log_std");
      p.action_size_ = p.net_.output_size() / 2;
      return p;
    }
    p.action_size_ = p.net_.output_size();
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
