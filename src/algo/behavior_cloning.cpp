// Behaviour cloning (Pomerleau 1988) by minibatch Adam on -log pi(a | s).
#include "psd/algo/behavior_cloning.hpp"

#include <algorithm>
#include <cmath>

#include "psd/algo/common/batched_rollout.hpp"
#include "psd/core/error.hpp"
#include "psd/core/interrupt.hpp"

namespace psd::algo {

void BehaviorCloningOptions::validate() const {
  if (iterations < 0 || batch_size < 1 || !(learning_rate > 0) || !(initial_std > 0))
    throw InvalidArgument("BehaviorCloningOptions: need iterations >= 0, batch_size >= 1, learning_rate > 0");
}

BehaviorCloningResult behavior_cloning(const std::vector<env::Trajectory>& demos, int observation_size, int action_size,
                                       const BehaviorCloningOptions& options) {
  options.validate();
  if (demos.empty()) throw InvalidArgument("behavior_cloning: no demonstrations");
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const auto finite = [](const std::vector<float>& v) {
      return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
    };
    if (!finite(demos[i].observations) || !finite(demos[i].actions))
      throw InvalidArgument("demonstration " + std::to_string(i) + ": its observations or actions are not all finite");
  }
  MatrixF obs, act;
  VectorF unused;
  stack_steps(demos, std::vector<double>(demos.size(), 1.0), observation_size, action_size, obs, act, unused);
  Rng rng(options.seed);
  GaussianMlp policy(observation_size, action_size, options.hidden, rng, options.initial_std, options.policy_std);
  Adam adam(policy.num_parameters(), options.learning_rate);
  const auto n = obs.rows();
  MatrixF bo(options.batch_size, observation_size), ba(options.batch_size, action_size);
  const VectorF w = VectorF::Constant(options.batch_size, -1.0f / static_cast<float>(options.batch_size));
  VectorF grad(policy.num_parameters());
  MlpWorkspace workspace;
  for (int it = 0; it < options.iterations; ++it) {
    check_interrupt();
    for (int r = 0; r < options.batch_size; ++r) {
      const auto pick = static_cast<Eigen::Index>(rng.uniform_int(static_cast<std::uint64_t>(n)));
      bo.row(r) = obs.row(pick);
      ba.row(r) = act.row(pick);
    }
    grad.setZero();
    policy.weighted_log_prob(bo, ba, w, &grad, &workspace);  // gradient of the mean negative log-likelihood
    adam.step(policy.parameters(), grad);
  }
  const double ll = policy.weighted_log_prob(obs, act, VectorF::Constant(n, 1.0f / static_cast<float>(n)), nullptr);
  return {std::move(policy), ll};
}

}  // namespace psd::algo
