#pragma once
// Behaviour cloning: maximum likelihood of the demonstrated (observation,
// action) pairs under a Gaussian MLP policy; also the initialisation that
// Section 4.3 uses for the other learners.
#include <cstdint>
#include <vector>

#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/env/trajectory.hpp"

namespace psd::algo {

struct BehaviorCloningOptions {
  int iterations = 3000;        // Adam steps
  int batch_size = 256;         // pairs per step, drawn with replacement
  double learning_rate = 1e-3;
  std::vector<int> hidden{64, 64, 64, 64};
  float initial_std = 0.5f;
  // the policy's standard deviation: a head of the network (Appendix C's
  // words; the default, as Table 2's headline) or one parameter per action
  // dimension (GaussianMlp; the experiments' policy-std reading)
  PolicyStd policy_std = PolicyStd::kState;
  std::uint64_t seed = 0;
  void validate() const;
};

struct BehaviorCloningResult {
  GaussianMlp policy;
  double final_log_likelihood = 0;  // mean log pi(a | s) over all pairs
};

BehaviorCloningResult behavior_cloning(const std::vector<env::Trajectory>& demos, int observation_size, int action_size,
                                       const BehaviorCloningOptions& options = {});

}  // namespace psd::algo
