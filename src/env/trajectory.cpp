#include "psd/env/trajectory.hpp"

#include <fmt/format.h>

#include "psd/core/error.hpp"

namespace psd::env {

Trajectory rollout(const env::Environment& env, std::uint64_t seed, const ActFunction& act) {
  const int no = env.observation_size(), na = env.action_size();
  auto state = env.new_state();
  Trajectory tr;
  tr.features = Vector::Zero(static_cast<Eigen::Index>(env.feature_names().size()));
  tr.observations.reserve(static_cast<std::size_t>(env.max_steps()) * no);
  tr.actions.reserve(static_cast<std::size_t>(env.max_steps()) * na);
  std::vector<float> obs(no), next(no), action(na);
  env.reset(*state, seed, obs.data());
  double xy[2];
  const bool has_position = env.position(*state, xy);
  if (has_position) tr.positions.insert(tr.positions.end(), xy, xy + 2);
  for (int t = 0; t < env.max_steps(); ++t) {
    act(obs.data(), action.data());
    tr.observations.insert(tr.observations.end(), obs.begin(), obs.end());
    tr.actions.insert(tr.actions.end(), action.begin(), action.end());
    const env::StepOutcome out = env.step(*state, action.data(), next.data(), tr.features.data());
    ++tr.steps;
    if (has_position && env.position(*state, xy)) tr.positions.insert(tr.positions.end(), xy, xy + 2);
    std::swap(obs, next);
    if (out.terminated || out.truncated) {
      tr.terminated = out.terminated;
      break;
    }
  }
  return tr;
}

void Spaces::validate() const {
  if (observation_size < 1 || action_size < 1) throw InvalidArgument("the observation and action sizes must be >= 1");
  if (feature_names.empty()) throw InvalidArgument("the environment has no features");
}

Spaces spaces_of(const Environment& env) { return {env.observation_size(), env.action_size(), env.feature_names()}; }

namespace {
Matrix stacked_features(const std::vector<Trajectory>& trajectories) {
  if (trajectories.empty()) throw InvalidArgument("feature_set: no trajectories");
  Matrix f(static_cast<Eigen::Index>(trajectories.size()), trajectories[0].features.size());
  for (std::size_t i = 0; i < trajectories.size(); ++i) {
    if (trajectories[i].features.size() != f.cols())
      throw InvalidArgument(fmt::format("feature_set: trajectory {} has {} features, trajectory 0 has {}", i,
                                        trajectories[i].features.size(), f.cols()));
    f.row(static_cast<Eigen::Index>(i)) = trajectories[i].features.transpose();
  }
  return f;
}

SampleSet finite_feature_set(const std::vector<std::string>& names, const Matrix& f, std::vector<std::string> labels) {
  if (f.rows() == 0) throw InvalidArgument("feature_set: no trajectories");
  // features of simulated trajectories: NaN or inf means the policy (or the
  // simulation) diverged, not that the user's input was wrong
  for (Eigen::Index i = 0; i < f.rows(); ++i)
    if (!f.row(i).allFinite())
      throw NumericalError(fmt::format("trajectory {} of {} has non-finite features: the policy or the simulation diverged "
                                       "(lower the learning rate, or resume from an earlier checkpoint)",
                                       i, f.rows()));
  return SampleSet(f, {}, names, std::move(labels));
}
}  // namespace

SampleSet feature_set(const env::Environment& env, const std::vector<Trajectory>& trajectories,
                      std::vector<std::string> labels) {
  return finite_feature_set(env.feature_names(), stacked_features(trajectories), std::move(labels));
}

SampleSet feature_set(const std::vector<std::string>& feature_names, const std::vector<Trajectory>& trajectories,
                      std::vector<std::string> labels) {
  return finite_feature_set(feature_names, stacked_features(trajectories), std::move(labels));
}

SampleSet feature_set(const std::vector<std::string>& feature_names, const Matrix& f, std::vector<std::string> labels) {
  return finite_feature_set(feature_names, f, std::move(labels));
}

SampleSet feature_set(const env::Environment& env, const Matrix& f, std::vector<std::string> labels) {
  return finite_feature_set(env.feature_names(), f, std::move(labels));
}

}  // namespace psd::env
