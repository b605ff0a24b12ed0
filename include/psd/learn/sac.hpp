#pragma once
// Soft actor-critic (Haarnoja et al. 2018) in libtorch: twin Q networks with
// Polyak-averaged targets, a tanh-squashed Gaussian actor, automatic entropy
// temperature and a uniform replay buffer. Used to train the Reacher experts
// that produce the demonstrations of Section 4.3. Requires libtorch.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "psd/env/environment.hpp"

namespace psd::learn {

struct SacOptions {
  int total_steps = 20000;  // environment steps
  int start_steps = 2000;   // uniform random actions before the actor acts
  int update_after = 1000;  // first gradient update
  int batch_size = 256;
  int hidden = 256;         // two hidden ReLU layers of this width (actor and critics)
  double learning_rate = 3e-4;
  double discount = 0.99;
  double polyak = 0.995;    // target <- polyak * target + (1 - polyak) * online
  int eval_every = 2000;    // steps between deterministic evaluations (0: never); the best actor is kept
  int eval_episodes = 5;    // episodes per evaluation (seeded apart from training)
  std::uint64_t seed = 0;
  void validate() const;
};

// reward of one step from the observation before it, the action and the
// features this step added (env feature order)
using RewardFunction = std::function<double(const float* observation, const float* action, const double* step_features)>;

// A trained actor: deterministic action tanh(mean(observation)).
class SacActor {
 public:
  SacActor(int observation_size, int action_size, int hidden);
  ~SacActor();
  SacActor(SacActor&&) noexcept;
  SacActor& operator=(SacActor&&) noexcept;
  void act(const float* observation, float* action) const;  // deterministic, in [-1, 1]
  void save(const std::string& path) const;                 // torch::save of the module
  static SacActor load(const std::string& path, int observation_size, int action_size, int hidden);
  struct Impl;
  Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct SacProgress {
  int step = 0;
  double last_return = 0;  // return of the last finished episode
  double alpha = 0;        // entropy temperature
};

struct SacResult {
  SacActor actor;                       // the best actor by evaluation return (the last one without evaluations)
  std::vector<double> episode_returns;  // training episodes
  std::vector<double> eval_returns;     // mean deterministic return at each evaluation
  int best_step = 0;                    // step of the kept actor
};

SacResult train_sac(const env::Environment& env, const RewardFunction& reward, const SacOptions& options,
                    const std::function<void(const SacProgress&)>& on_progress = {});

}  // namespace psd::learn
