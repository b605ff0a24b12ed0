#include "psd/algo/common/batched_rollout.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "psd/core/error.hpp"
#include "psd/core/interrupt.hpp"

namespace psd::algo {

void noisy_action(const float* mean, const float* sigma, int size, Rng& noise, bool deterministic, float* action) {
  for (int k = 0; k < size; ++k)
    action[k] = mean[k] + (deterministic ? 0.0f : sigma[k] * static_cast<float>(noise.normal()));
}

namespace {

// Episodes [first, first + n) of the batch in lockstep: one environment state
// each, the policy's forward pass on the live ones.
void run_block(const env::Environment& env, const GaussianMlp& policy, const RolloutBatchOptions& options, int first, int n,
               std::vector<env::Trajectory>& out) {
  const int no = env.observation_size(), na = env.action_size();
  const auto nf = static_cast<Eigen::Index>(env.feature_names().size());
  std::vector<std::unique_ptr<env::EnvState>> states;
  std::vector<Rng> noise;
  MatrixF obs(n, no);
  for (int i = 0; i < n; ++i) {
    const std::size_t slot = static_cast<std::size_t>(first + i);
    const std::uint64_t episode = options.episodes.empty() ? slot : options.episodes[slot];
    states.push_back(env.new_state());
    env.reset(*states[i], Rng::child(options.seed, 2 * episode).next_u64(), obs.row(i).data());
    noise.push_back(Rng::child(options.seed, 2 * episode + 1));
    env::Trajectory& tr = out[slot];
    tr.features = Vector::Zero(nf);
    tr.observations.reserve(static_cast<std::size_t>(env.max_steps()) * no);
    tr.actions.reserve(static_cast<std::size_t>(env.max_steps()) * na);
    double xy[2];
    if (options.record_positions && env.position(*states[i], xy)) {
      tr.positions.reserve(2 * (static_cast<std::size_t>(env.max_steps()) + 1));
      tr.positions.assign(xy, xy + 2);
    }
  }
  std::vector<int> live(n);
  for (int i = 0; i < n; ++i) live[i] = i;
  // buffers reused by every step: nothing is allocated inside the step loop
  MatrixF batch(n, no), mu(n, na), sigma(n, na);
  MlpWorkspace ws;
  std::vector<float> action(na);
  std::vector<int> still;
  still.reserve(n);
  for (int t = 0; t < env.max_steps() && !live.empty(); ++t) {
    check_interrupt();
    const auto rows = static_cast<Eigen::Index>(live.size());
    for (Eigen::Index r = 0; r < rows; ++r) batch.row(r) = obs.row(live[static_cast<std::size_t>(r)]);
    policy.mean_std_into(batch.topRows(rows), mu, sigma, ws);
    still.clear();
    for (std::size_t r = 0; r < live.size(); ++r) {
      const int i = live[r];
      env::Trajectory& tr = out[static_cast<std::size_t>(first + i)];
      const auto row = static_cast<Eigen::Index>(r);
      noisy_action(&mu(row, 0), &sigma(row, 0), na, noise[i], options.deterministic, action.data());
      tr.observations.insert(tr.observations.end(), obs.row(i).data(), obs.row(i).data() + no);
      tr.actions.insert(tr.actions.end(), action.begin(), action.end());
      const env::StepOutcome o = env.step(*states[i], action.data(), obs.row(i).data(), tr.features.data());
      ++tr.steps;
      double xy[2];
      if (options.record_positions && env.position(*states[i], xy)) tr.positions.insert(tr.positions.end(), xy, xy + 2);
      if (o.terminated) tr.terminated = true;
      if (!o.terminated && !o.truncated) still.push_back(i);
    }
    std::swap(live, still);
  }
}

}  // namespace

EpisodeActor::EpisodeActor(const GaussianMlp& policy, std::uint64_t seed, std::uint64_t episode, bool deterministic)
    : policy_(policy), noise_(Rng::child(seed, 2 * episode + 1)), deterministic_(deterministic),
      observation_(1, policy.observation_size()) {}

void EpisodeActor::act(const float* observation, float* action) {
  observation_ = Eigen::Map<const MatrixF>(observation, 1, policy_.observation_size());
  policy_.mean_std_into(observation_, mean_, sigma_, workspace_);
  noisy_action(mean_.data(), sigma_.data(), policy_.action_size(), noise_, deterministic_, action);
}

std::vector<env::Trajectory> collect_rollouts(const env::Environment& env, const GaussianMlp& policy,
                                         const RolloutBatchOptions& options) {
  if (options.episodes.empty() && options.count < 1) throw InvalidArgument("collect_rollouts: count must be >= 1");
  if (options.max_live < 1) throw InvalidArgument("collect_rollouts: max_live must be >= 1");
  if (policy.observation_size() != env.observation_size() || policy.action_size() != env.action_size())
    throw InvalidArgument("collect_rollouts: the policy's sizes do not match the environment " + env.name());
  const int n = options.episodes.empty() ? options.count : static_cast<int>(options.episodes.size());
  std::vector<env::Trajectory> out(static_cast<std::size_t>(n));
  // at most max_live environment states exist at once (a MuJoCo state is a few MB)
  for (int first = 0; first < n; first += options.max_live)
    run_block(env, policy, options, first, std::min(options.max_live, n - first), out);
  return out;
}

void stack_steps(const std::vector<env::Trajectory>& trajectories, const std::vector<double>& step_weight, int obs_size,
                 int act_size, MatrixF& observations, MatrixF& actions, VectorF& weights) {
  if (step_weight.size() != trajectories.size())
    throw InvalidArgument(fmt::format("stack_steps: {} weights for {} trajectories", step_weight.size(), trajectories.size()));
  Eigen::Index total = 0;
  // every trajectory as wide as the spaces: a narrower one would be read past its end, a wider one misaligned
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const auto& t = trajectories[i];
    const auto steps = static_cast<std::size_t>(std::max(t.steps, 0));
    if (t.steps < 0 || t.observations.size() != steps * static_cast<std::size_t>(obs_size) ||
        t.actions.size() != steps * static_cast<std::size_t>(act_size))
      throw InvalidArgument(fmt::format(
          "trajectory {}: {} steps with {} observation values and {} action values; the environment's spaces need {} x {} and "
          "{} x {}",
          i, t.steps, t.observations.size(), t.actions.size(), t.steps, obs_size, t.steps, act_size));
    total += t.steps;
  }
  observations.resize(total, obs_size);
  actions.resize(total, act_size);
  weights.resize(total);
  Eigen::Index row = 0;
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    const auto& t = trajectories[i];
    observations.middleRows(row, t.steps) = Eigen::Map<const MatrixF>(t.observations.data(), t.steps, obs_size);
    actions.middleRows(row, t.steps) = Eigen::Map<const MatrixF>(t.actions.data(), t.steps, act_size);
    weights.segment(row, t.steps).setConstant(static_cast<float>(step_weight[i]));
    row += t.steps;
  }
}

}  // namespace psd::algo
