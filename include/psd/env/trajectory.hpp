#pragma once
// A trajectory of an Environment and one rollout of a policy, with everything
// the learners need:
// observations, actions, positions (for figures) and the trajectory features
// f(xi) of the paper.
#include <cstdint>
#include <functional>
#include <vector>

#include "psd/core/sample_set.hpp"
#include "psd/env/environment.hpp"

namespace psd::env {

struct Trajectory {
  int steps = 0;
  std::vector<float> observations;  // steps x observation_size (the observation each action saw)
  std::vector<float> actions;       // steps x action_size (as the policy produced them, before clipping)
  std::vector<double> positions;    // (steps + 1) x 2 when the environment reports positions
  Vector features;                  // f(xi), feature_names().size()
  bool terminated = false;
};

// A policy for one episode: writes action_size() floats for an observation.
using ActFunction = std::function<void(const float* observation, float* action)>;

// Runs one episode of env from reset(seed) until it terminates or truncates.
Trajectory rollout(const env::Environment& env, std::uint64_t seed, const ActFunction& act);

// The features of trajectories as a sample set (uniform weights, env feature
// names). NumericalError when a trajectory has NaN or infinite features.
SampleSet feature_set(const env::Environment& env, const std::vector<Trajectory>& trajectories,
                      std::vector<std::string> labels = {});
// The same from trajectories' features already stacked, one row each.
SampleSet feature_set(const env::Environment& env, const Matrix& features, std::vector<std::string> labels = {});
// The same under feature names of one's own (an environment's Spaces).
SampleSet feature_set(const std::vector<std::string>& feature_names, const std::vector<Trajectory>& trajectories,
                      std::vector<std::string> labels = {});
SampleSet feature_set(const std::vector<std::string>& feature_names, const Matrix& features, std::vector<std::string> labels = {});

}  // namespace psd::env
