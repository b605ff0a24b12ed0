#pragma once
// The environment interface of the policy-learning layer, in the spirit of
// Gymnasium's reset(seed) / step(action) -> (observation, terminated,
// truncated). An Environment is an immutable specification shared across
// threads; everything that changes during a rollout lives in its EnvState.
// Besides observations, a step adds to a per-trajectory feature vector (the
// paper's f(xi)), whose names and sense the environment declares.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "psd/core/sense.hpp"

namespace psd::env {

// Mutable per-rollout state; each environment defines its own.
struct EnvState {
  virtual ~EnvState() = default;
  int t = 0;  // steps taken in this episode
};

struct StepOutcome {
  bool terminated = false;  // reached a terminal state (e.g. the goal)
  bool truncated = false;   // hit the step limit
};

class Environment {
 public:
  virtual ~Environment() = default;
  virtual std::string name() const = 0;
  virtual int observation_size() const = 0;
  virtual int action_size() const = 0;
  virtual int max_steps() const = 0;  // episodes are truncated after this many steps
  virtual std::vector<std::string> feature_names() const = 0;
  virtual Sense sense() const { return Sense::kCost; }

  virtual std::unique_ptr<EnvState> new_state() const = 0;
  // Starts an episode; writes observation_size() floats. Same seed, same episode.
  virtual void reset(EnvState& state, std::uint64_t seed, float* observation) const = 0;
  // Applies action_size() floats (clipped by the environment), writes the next
  // observation and adds this step's contribution to `features`
  // (feature_names().size() doubles).
  virtual StepOutcome step(EnvState& state, const float* action, float* observation, double* features) const = 0;
  // Optional 2-D position of the agent for figures (x, y); default none.
  virtual bool position(const EnvState& /*state*/, double* /*xy*/) const { return false; }
};

// What a learner reads of an environment that it does not step itself: the
// sizes of its spaces and the names of its episode features. An environment
// stepped elsewhere (psd.train's Python loop over a Gymnasium-style
// environment) is described by these alone, its rollouts handed in.
struct Spaces {
  int observation_size = 0;
  int action_size = 0;
  std::vector<std::string> feature_names;
  void validate() const;  // InvalidArgument: sizes >= 1 and at least one feature
};
Spaces spaces_of(const Environment& env);

}  // namespace psd::env
