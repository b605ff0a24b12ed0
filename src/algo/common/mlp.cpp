#include "psd/algo/common/mlp.hpp"

#include "model_json.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>

#include "psd/core/error.hpp"

namespace psd::algo {

std::vector<int> mlp_sizes(int inputs, const std::vector<int>& hidden, int outputs) {
  std::vector<int> sizes{inputs};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(outputs);
  return sizes;
}

nlohmann::json parse_model_json(const std::string& text, const std::string& what, const std::string& format) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InvalidArgument(what + " is not JSON: " + e.what());
  }
  if (!has_format(j, format)) throw InvalidArgument(what + ": unknown format (want " + format + ")");
  return j;
}

std::string to_string(Activation a) { return a == Activation::kRelu ? "relu" : "tanh"; }

Activation parse_activation(const std::string& text) {
  if (text == "tanh") return Activation::kTanh;
  if (text == "relu") return Activation::kRelu;
  throw InvalidArgument("unknown activation '" + text + "' (want tanh or relu)");
}

DenseLayers::DenseLayers(std::vector<int> sizes, Activation activation) : sizes_(std::move(sizes)), activation_(activation) {
  if (sizes_.size() < 2) throw InvalidArgument("DenseLayers: need an input and an output size");
  for (int s : sizes_)
    if (s < 1) throw InvalidArgument("DenseLayers: layer sizes must be >= 1");
  // counted in 64 bits: a network's parameters are indexed by int
  std::int64_t total = 0;
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) total += static_cast<std::int64_t>(sizes_[l]) * sizes_[l + 1] + sizes_[l + 1];
  if (total > std::numeric_limits<int>::max())
    throw InvalidArgument("DenseLayers: " + std::to_string(total) + " parameters, more than a network may have (2^31 - 1)");
  int offset = 0;
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    const int in = sizes_[l], out = sizes_[l + 1];
    layers_.push_back({offset, offset + in * out, in, out});
    offset += in * out + out;
  }
  end_ = offset;
}

void DenseLayers::initialise(float* params, Rng& rng) const {
  for (const Layer& l : layers_) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(l.in));
    for (int i = 0; i < l.in * l.out; ++i) params[l.offset_w + i] = static_cast<float>(bound * (2 * rng.uniform() - 1));
    std::fill(params + l.offset_b, params + l.offset_b + l.out, 0.0f);
  }
}

namespace {
float* grow(std::vector<float>& v, Eigen::Index size) {
  if (v.size() < static_cast<std::size_t>(size)) v.resize(static_cast<std::size_t>(size));
  return v.data();
}
}  // namespace

Eigen::Map<MatrixF> DenseLayers::forward(const float* params, const Eigen::Ref<const MatrixF>& input, MlpWorkspace& ws) const {
  const auto rows = input.rows();
  const int last = num_layers() - 1;
  ws.activations.resize(layers_.size() + 1);
  Eigen::Map<MatrixF>(grow(ws.activations[0], rows * input_size()), rows, input_size()) = input;
  for (int l = 0; l <= last; ++l) {
    const Layer& L = layers_[static_cast<std::size_t>(l)];
    const Eigen::Map<const MatrixF> in(ws.activations[static_cast<std::size_t>(l)].data(), rows, L.in);
    Eigen::Map<MatrixF> out(grow(ws.activations[static_cast<std::size_t>(l) + 1], rows * L.out), rows, L.out);
    const Eigen::Map<const MatrixF> w(params + L.offset_w, L.out, L.in);
    const Eigen::Map<const VectorF> b(params + L.offset_b, L.out);
    out.noalias() = in * w.transpose();
    out.rowwise() += b.transpose();
    if (l < last) {
      if (activation_ == Activation::kTanh)
        out = out.array().tanh();
      else
        out = out.array().max(0.0f);
    }
  }
  return {ws.activations.back().data(), rows, output_size()};
}

void DenseLayers::forward_rowwise(const float* params, const Eigen::Ref<const MatrixF>& input, float* out, MlpWorkspace& ws) const {
  const int width = *std::max_element(sizes_.begin(), sizes_.end());
  // Eigen allocates them aligned, so every row's vector code starts at the same
  // element and every row takes the same instructions
  VectorF& a = ws.row_a;
  VectorF& z = ws.row_z;
  if (a.size() < width) a.resize(width);
  if (z.size() < width) z.resize(width);
  const int last = num_layers() - 1;
  for (Eigen::Index r = 0; r < input.rows(); ++r) {
    a.head(input_size()) = input.row(r).transpose();
    for (int l = 0; l <= last; ++l) {
      const Layer& L = layers_[static_cast<std::size_t>(l)];
      const Eigen::Map<const MatrixF> w(params + L.offset_w, L.out, L.in);
      const Eigen::Map<const VectorF> b(params + L.offset_b, L.out);
      z.head(L.out).noalias() = w * a.head(L.in);
      z.head(L.out) += b;
      if (l < last) {
        if (activation_ == Activation::kTanh)
          z.head(L.out) = z.head(L.out).array().tanh().matrix();
        else
          z.head(L.out) = z.head(L.out).array().max(0.0f).matrix();
      }
      a.swap(z);
    }
    std::copy(a.data(), a.data() + output_size(), out + r * output_size());
  }
}

void DenseLayers::backward(const float* params, Eigen::Index rows, MlpWorkspace& ws, float* grad, float* grad_input) const {
  std::vector<float>* upstream = &ws.grad_out;
  for (int l = num_layers() - 1; l >= 0; --l) {
    const Layer& L = layers_[static_cast<std::size_t>(l)];
    const Eigen::Map<const MatrixF> gl(upstream->data(), rows, L.out);
    const Eigen::Map<const MatrixF> in(ws.activations[static_cast<std::size_t>(l)].data(), rows, L.in);
    const Eigen::Map<const MatrixF> w(params + L.offset_w, L.out, L.in);
    if (grad) {
      Eigen::Map<MatrixF> gw(grad + L.offset_w, L.out, L.in);
      Eigen::Map<VectorF> gb(grad + L.offset_b, L.out);
      gw.noalias() += gl.transpose() * in;
      gb += gl.colwise().sum().transpose();
    }
    if (l > 0) {
      // through this layer's weights and the previous layer's nonlinearity
      std::vector<float>& next = upstream == &ws.grad_out ? ws.grad_hidden : ws.grad_out;
      Eigen::Map<MatrixF> gh(grow(next, rows * L.in), rows, L.in);
      gh.noalias() = gl * w;
      if (activation_ == Activation::kTanh)
        gh = gh.array() * (1.0f - in.array().square());  // tanh' = 1 - tanh^2
      else
        gh = (in.array() > 0.0f).select(gh.array(), 0.0f);  // relu' = [x > 0]
      upstream = &next;
    } else if (grad_input) {
      Eigen::Map<MatrixF>(grad_input, rows, L.in).noalias() = gl * w;
    }
  }
}

std::vector<std::vector<float>> DenseLayers::weights(const float* params) const {
  std::vector<std::vector<float>> out;
  for (const Layer& L : layers_) out.emplace_back(params + L.offset_w, params + L.offset_w + L.in * L.out);
  return out;
}

std::vector<std::vector<float>> DenseLayers::biases(const float* params) const {
  std::vector<std::vector<float>> out;
  for (const Layer& L : layers_) out.emplace_back(params + L.offset_b, params + L.offset_b + L.out);
  return out;
}

void DenseLayers::assign(float* params, const std::vector<std::vector<float>>& weights,
                         const std::vector<std::vector<float>>& biases) const {
  if (weights.size() != layers_.size() || biases.size() != layers_.size())
    throw InvalidArgument("wrong number of layers");
  for (std::size_t l = 0; l < layers_.size(); ++l) {
    const Layer& L = layers_[l];
    if (static_cast<int>(weights[l].size()) != L.in * L.out || static_cast<int>(biases[l].size()) != L.out)
      throw InvalidArgument("layer " + std::to_string(l) + " has the wrong size");
    std::copy(weights[l].begin(), weights[l].end(), params + L.offset_w);
    std::copy(biases[l].begin(), biases[l].end(), params + L.offset_b);
  }
}

Mlp::Mlp(std::vector<int> sizes, Rng& rng, Activation activation)
    : layers_(std::move(sizes), activation), params_(VectorF::Zero(layers_.num_parameters())) {
  layers_.initialise(params_.data(), rng);
}

Eigen::Map<MatrixF> Mlp::forward(const Eigen::Ref<const MatrixF>& input, MlpWorkspace& ws) const {
  if (input.cols() != input_size()) throw InvalidArgument("Mlp: input has " + std::to_string(input.cols()) + " columns, want " + std::to_string(input_size()));
  return layers_.forward(params_.data(), input, ws);
}

MatrixF Mlp::predict(const Eigen::Ref<const MatrixF>& input) const {
  MlpWorkspace ws;
  return forward(input, ws);
}

void Mlp::backward(const Eigen::Ref<const MatrixF>& grad_output, MlpWorkspace& ws, VectorF& gradient) const {
  const auto rows = grad_output.rows();
  Eigen::Map<MatrixF>(grow(ws.grad_out, rows * output_size()), rows, output_size()) = grad_output;
  layers_.backward(params_.data(), rows, ws, gradient.data());
}

void Mlp::backward_input(const Eigen::Ref<const MatrixF>& grad_output, MlpWorkspace& ws, float* grad_input) const {
  const auto rows = grad_output.rows();
  Eigen::Map<MatrixF>(grow(ws.grad_out, rows * output_size()), rows, output_size()) = grad_output;
  layers_.backward(params_.data(), rows, ws, nullptr, grad_input);
}

nlohmann::json layers_json(const std::string& format, const DenseLayers& layers, const float* params) {
  nlohmann::json j;
  j["format"] = format;
  j["layer_sizes"] = layers.sizes();
  j["activation"] = to_string(layers.activation());
  j["weights"] = layers.weights(params);  // each row-major out x in, like torch.nn.Linear.weight
  j["biases"] = layers.biases(params);
  return j;
}

DenseLayers read_layers(const nlohmann::json& j, const std::string& what, VectorF& params) {
  try {
    std::vector<int> sizes;
    for (const auto& size : j.at("layer_sizes"))
      sizes.push_back(static_cast<int>(checked_integer(size, "a layer size", 1, std::numeric_limits<int>::max())));
    DenseLayers layers(std::move(sizes), parse_activation(j.value("activation", "tanh")));
    // the file's own arrays first: their sizes are checked against the layers
    // before the parameters are allocated, so a file cannot claim gigabytes
    const auto weights = j.at("weights").get<std::vector<std::vector<float>>>();
    const auto biases = j.at("biases").get<std::vector<std::vector<float>>>();
    std::size_t given = 0;
    for (const auto& w : weights) given += w.size();
    for (const auto& b : biases) given += b.size();
    if (given != static_cast<std::size_t>(layers.num_parameters()))
      throw InvalidArgument("the weights and biases hold " + std::to_string(given) + " numbers, the layer sizes need " +
                            std::to_string(layers.num_parameters()));
    params = VectorF::Zero(layers.num_parameters());
    layers.assign(params.data(), weights, biases);
    return layers;
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(what + ": " + e.what());
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(what + ": " + e.what());
  }
}

std::string Mlp::to_json() const { return layers_json("psd-mlp-1", layers_, params_.data()).dump(); }

Mlp Mlp::from_json(const std::string& text) {
  const nlohmann::json j = parse_model_json(text, "network file", "psd-mlp-1");
  Mlp m;
  m.layers_ = read_layers(j, "network file", m.params_);
  return m;
}

}  // namespace psd::algo
