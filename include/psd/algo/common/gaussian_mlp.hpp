#pragma once
// Gaussian MLP policy: tanh hidden layers, a linear mean head, and a log
// standard deviation per action dimension that is either one parameter per
// dimension (PolicyStd::kGlobal, Spinning Up's MLPGaussianActor) or a second
// linear head of the same network, so that the standard deviation depends on
// the observation (PolicyStd::kState, as Appendix C describes the network:
// "a mean and standard deviation for each action dimension"), clamped to
// [kMinLogStd, kMaxLogStd] as Spinning Up's SAC actor clamps its own.
// Plain Eigen float with a hand-written backward pass (checked by central
// differences in tests/algo/gaussian_mlp_test.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "psd/algo/common/mlp.hpp"
#include "psd/core/rng.hpp"

namespace psd::algo {

// Where the policy's standard deviation comes from (docs/readings.md, policy-std).
enum class PolicyStd { kGlobal, kState };
std::string to_string(PolicyStd s);                 // "global" | "state"
PolicyStd parse_policy_std(const std::string& text);  // InvalidArgument for anything else

// the clamp of a state-dependent log standard deviation (natural log; the
// gradient is zero outside it)
inline constexpr float kMinLogStd = -20.0f;
inline constexpr float kMaxLogStd = 2.0f;

class GaussianMlp {
 public:
  // hidden: sizes of the tanh layers (the paper: 4 x 64). Weights: uniform
  // +-1/sqrt(fan_in) (PyTorch's nn.Linear default), biases zero, log_std = log(initial_std)
  // (kState: the log-std head's biases; its weights are initialised like the others').
  GaussianMlp(int observation_size, int action_size, std::vector<int> hidden, Rng& rng, float initial_std = 0.5f,
              PolicyStd std = PolicyStd::kGlobal);

  int observation_size() const { return net_.input_size(); }
  int action_size() const { return action_size_; }
  PolicyStd policy_std() const { return std_; }
  // the network's sizes: observation, hidden..., action (kState: 2 x action, the means then the log stds)
  const std::vector<int>& layer_sizes() const { return net_.sizes(); }
  int num_parameters() const { return static_cast<int>(params_.size()); }
  // all parameters, flat: for each layer W (row-major, out x in) then b; kGlobal: log_std last
  VectorF& parameters() { return params_; }
  const VectorF& parameters() const { return params_; }

  // means (B x action_size) for observations (B x observation_size)
  MatrixF mean(const MatrixF& observations) const;
  // log standard deviations (B x action_size): kGlobal's parameters on every row, or kState's clamped head
  MatrixF log_stds(const MatrixF& observations) const;
  // the same into the first B rows of `out` (resized to B x action_size when
  // it has fewer rows), row by row: a row's action does not depend on the
  // other rows (DenseLayers::forward_rowwise); what rollouts use
  void mean_into(const Eigen::Ref<const MatrixF>& observations, MatrixF& out, MlpWorkspace& ws) const;
  // means and standard deviations (not logs) row by row, as mean_into
  void mean_std_into(const Eigen::Ref<const MatrixF>& observations, MatrixF& mean, MatrixF& std, MlpWorkspace& ws) const;
  // kGlobal's log standard deviations; InvalidArgument for kState (they depend on the observation: log_stds)
  Eigen::Map<const VectorF> log_std() const;

  // sum over rows of weight_b * log pi(action_b | observation_b), and its
  // gradient with respect to parameters() (added into `gradient`)
  double weighted_log_prob(const MatrixF& observations, const MatrixF& actions, const VectorF& weights,
                           VectorF* gradient, MlpWorkspace* workspace = nullptr) const;
  // log pi(action_b | observation_b) per row, into out (resized to B)
  void log_probs(const MatrixF& observations, const MatrixF& actions, VectorF& out, MlpWorkspace* workspace = nullptr) const;

  // an action mean + std * N(0, 1), one observation
  void sample(const float* observation, float* action, Rng& rng) const;
  void mean_action(const float* observation, float* action) const;

  // JSON: {"format": "psd-gaussian-mlp-1", "layer_sizes": [...], "weights": [[...]], "biases": [[...]], "log_std": [...]};
  // kState: "std": "state" and no "log_std" (a file without "std" is kGlobal)
  std::string to_json() const;
  static GaussianMlp from_json(const std::string& text);

 private:
  GaussianMlp() = default;
  DenseLayers net_;  // observation, hidden..., action (kState: 2 x action); its parameters come first in params_
  PolicyStd std_ = PolicyStd::kGlobal;
  int action_size_ = 0;
  int offset_log_std_ = 0;  // kGlobal
  VectorF params_;
};

// Adam (Kingma & Ba 2015) on a flat parameter vector.
class Adam {
 public:
  explicit Adam(int size, double learning_rate, double beta1 = 0.9, double beta2 = 0.999, double epsilon = 1e-8);
  void step(VectorF& parameters, const VectorF& gradient);  // descent
  double learning_rate() const { return lr_; }
  // state for checkpoints
  VectorF m, v;
  long t = 0;

 private:
  double lr_, beta1_, beta2_, eps_;
};

}  // namespace psd::algo
