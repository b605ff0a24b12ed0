#pragma once
// Dense networks on a flat float parameter vector: tanh or ReLU hidden layers
// and a linear output layer, with a hand-written backward pass that gives the
// gradient with respect to the parameters, the input, or both. DenseLayers is
// the shared arithmetic (the Gaussian policy's mean network, SAC's actor and
// critics use it too); Mlp is a plain network with its own parameters, for
// value functions and GAIL's discriminator.
// Cost: forward and each of the two backward products are O(rows * sum of
// in * out over the layers) multiply-adds.
#include <string>
#include <vector>

#include "psd/core/rng.hpp"

namespace psd::algo {

using MatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using VectorF = Eigen::VectorXf;

// Reusable buffers for the forward and backward passes: they only grow, so a
// training loop that passes the same workspace allocates nothing after the
// first iterations.
struct MlpWorkspace {
  std::vector<std::vector<float>> activations;  // per layer, rows x width
  std::vector<float> grad_out, grad_hidden;
  VectorF row_a, row_z;  // forward_rowwise's two row buffers (aligned by Eigen)
  std::vector<float> head;  // GaussianMlp's row-wise outputs with a state-dependent std
};

// {inputs, hidden..., outputs}
std::vector<int> mlp_sizes(int inputs, const std::vector<int>& hidden, int outputs);

// The nonlinearity of the hidden layers (the output layer is linear).
enum class Activation { kTanh, kRelu };
std::string to_string(Activation a);         // "tanh" | "relu"
Activation parse_activation(const std::string& text);  // InvalidArgument for anything else

class DenseLayers {
 public:
  DenseLayers() = default;
  // sizes: input, hidden..., output (at least two entries, all >= 1)
  explicit DenseLayers(std::vector<int> sizes, Activation activation = Activation::kTanh);

  const std::vector<int>& sizes() const { return sizes_; }
  int input_size() const { return sizes_.front(); }
  int output_size() const { return sizes_.back(); }
  int num_layers() const { return static_cast<int>(layers_.size()); }
  int num_parameters() const { return end_; }  // for each layer W (row-major, out x in) then b
  Activation activation() const { return activation_; }

  // uniform +-1/sqrt(fan_in) weights (PyTorch's nn.Linear default), zero biases
  void initialise(float* params, Rng& rng) const;
  // forward pass into ws.activations; returns the rows x output_size outputs
  Eigen::Map<MatrixF> forward(const float* params, const Eigen::Ref<const MatrixF>& input, MlpWorkspace& ws) const;
  // The same outputs row by row (matrix-vector products on aligned buffers),
  // into out, row-major rows x output_size: each row's numbers depend on that
  // row alone, bit for bit, not on the batch around it or its place in it (a
  // batched product rounds the rows of its remainder panel differently, and
  // vector code on unaligned rows peels a different head). What rollouts
  // use, so that an episode is the same in any batch. No backward() after it.
  void forward_rowwise(const float* params, const Eigen::Ref<const MatrixF>& input, float* out, MlpWorkspace& ws) const;
  // after forward() on the same workspace, with ws.grad_out holding dL/d(output)
  // (rows x output_size): adds dL/d(params) into grad (skipped when null) and,
  // when grad_input is not null, writes dL/d(input) there (rows x input_size,
  // row-major). Overwrites ws.grad_out.
  void backward(const float* params, Eigen::Index rows, MlpWorkspace& ws, float* grad, float* grad_input = nullptr) const;

  // per layer: weights (row-major out x in) and biases, for JSON files
  std::vector<std::vector<float>> weights(const float* params) const;
  std::vector<std::vector<float>> biases(const float* params) const;
  // the inverse; throws InvalidArgument naming the layer when a size is wrong
  void assign(float* params, const std::vector<std::vector<float>>& weights, const std::vector<std::vector<float>>& biases) const;

 private:
  struct Layer {
    int offset_w, offset_b, in, out;
  };
  std::vector<int> sizes_;
  std::vector<Layer> layers_;
  int end_ = 0;
  Activation activation_ = Activation::kTanh;
};

class Mlp {
 public:
  // sizes: input, hidden..., output
  Mlp(std::vector<int> sizes, Rng& rng, Activation activation = Activation::kTanh);

  int input_size() const { return layers_.input_size(); }
  int output_size() const { return layers_.output_size(); }
  int num_parameters() const { return static_cast<int>(params_.size()); }
  VectorF& parameters() { return params_; }
  const VectorF& parameters() const { return params_; }

  // rows x output_size for rows x input_size inputs
  MatrixF predict(const Eigen::Ref<const MatrixF>& input) const;
  Eigen::Map<MatrixF> forward(const Eigen::Ref<const MatrixF>& input, MlpWorkspace& ws) const;
  // after forward() on ws: adds the parameter gradient of sum(grad_output .* output) into gradient
  void backward(const Eigen::Ref<const MatrixF>& grad_output, MlpWorkspace& ws, VectorF& gradient) const;
  // after forward() on ws: the input gradient of sum(grad_output .* output), rows x input_size
  // row-major into grad_input (the parameters' gradient is not formed)
  void backward_input(const Eigen::Ref<const MatrixF>& grad_output, MlpWorkspace& ws, float* grad_input) const;

  // JSON: {"format": "psd-mlp-1", "layer_sizes": [...], "activation": "tanh"|"relu", "weights": [[...]], "biases": [[...]]}
  std::string to_json() const;
  static Mlp from_json(const std::string& text);

 private:
  Mlp() = default;
  DenseLayers layers_;
  VectorF params_;
};

}  // namespace psd::algo
