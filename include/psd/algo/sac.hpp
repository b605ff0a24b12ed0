#pragma once
// Soft actor-critic (Haarnoja et al. 2018, "Soft Actor-Critic Algorithms and
// Applications", with the automatic entropy temperature) on psd's Eigen dense
// layers, in float: twin Q networks with Polyak-averaged targets, a
// tanh-squashed Gaussian actor with the change-of-variables correction of the
// log-probability, a replay ring buffer and one gradient step per
// environment step after `update_after`. Used to train the Reacher experts
// that produce the demonstrations of Section 4.3.
//
// Per gradient step the cost is about 16 * batch_size * hidden^2
// multiply-adds (the actor once forward and backward, the target actor once,
// each critic and its target forward and backward twice); two threads share
// it (the critics apart, the actor's batch in two fixed halves), and the
// step loop allocates nothing after the first update apart from the threads.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "psd/algo/common/mlp.hpp"
#include "psd/env/environment.hpp"

namespace psd::algo {

struct SacOptions {
  int total_steps = 20000;   // environment steps
  int start_steps = 2000;    // uniform random actions in [-1, 1] before the actor acts
  int update_after = 1000;   // first gradient update (needs update_after <= total_steps)
  int batch_size = 256;      // transitions per gradient step, drawn uniformly from the buffer
  int hidden = 256;          // two hidden ReLU layers of this width (actor and critics)
  int buffer_size = 0;       // replay capacity in transitions; 0: total_steps (nothing is overwritten)
  double learning_rate = 3e-4;  // Adam, for the actor, the critics and log(temperature)
  double discount = 0.99;    // gamma in (0, 1]
  double polyak = 0.995;     // target <- polyak * target + (1 - polyak) * online, polyak in [0, 1)
  int eval_every = 2000;     // steps between deterministic evaluations (0: never); the best actor is kept
  int eval_episodes = 5;     // episodes per evaluation (seeded apart from training)
  std::uint64_t seed = 0;
  int jobs = 0;              // threads for the twin critics and the actor's two row halves (0: this process's share of the
                             // cores, resolve_jobs); the numbers are the same for any value
  // Checkpoints: the whole training state (networks, targets, temperature,
  // the four Adam states, the replay ring and its cursor, the RNG, the
  // episode counter, returns and evaluations so far) as JSON, written through
  // write_file_atomic() at the first episode boundary at or after every
  // `checkpoint_every` steps (0: never) and once more when training ends.
  // A run resumed from any of them gives the same result, byte for byte, as
  // one never stopped; resuming from the final one returns at once.
  int checkpoint_every = 0;
  std::string checkpoint_path;  // needed when checkpoint_every > 0; empty: no checkpoints
  std::string resume_from;      // a checkpoint written with the same options (jobs aside); InputError naming the file otherwise
  void validate() const;     // InvalidArgument naming the field and its constraint
};

// Reward of one step from the observation before it, the action (in [-1, 1])
// and the features this step added (the environment's feature order).
using RewardFunction = std::function<double(const float* observation, const float* action, const double* step_features)>;

// The actor: observation -> hidden ReLU layers -> (mean, log std) per action
// dimension; log std is clamped to [-20, 2]. A sampled action is tanh(mean +
// std * N(0, 1)), the deterministic one tanh(mean); both lie in [-1, 1].
class SacActor {
 public:
  SacActor(int observation_size, int action_size, int hidden, Rng& rng);

  int observation_size() const { return net_.input_size(); }
  int action_size() const { return net_.output_size() / 2; }
  const DenseLayers& net() const { return net_; }
  VectorF& parameters() { return params_; }
  const VectorF& parameters() const { return params_; }

  // deterministic action tanh(mean(observation)); `ws` is scratch
  void act(const float* observation, float* action, MlpWorkspace& ws) const;
  void act(const float* observation, float* action) const;
  // a stochastic action tanh(mean + exp(log_std) * noise), the policy SAC trained
  void sample(const float* observation, float* action, Rng& rng, MlpWorkspace& ws) const;

  // JSON: {"format": "psd-sac-actor-1", "layer_sizes": [obs, hidden, hidden, 2 * actions],
  //        "activation": "relu", "weights": [[...]], "biases": [[...]]}
  std::string to_json() const;
  static SacActor from_json(const std::string& text);  // InvalidArgument when malformed
  void save(const std::string& path) const;            // written to a temporary name, then renamed
  static SacActor load(const std::string& path);       // InputError naming the file

 private:
  SacActor() = default;
  DenseLayers net_;
  VectorF params_;
};

struct SacProgress {
  int step = 0;            // environment steps done
  int total_steps = 0;
  double last_return = 0;  // return of the last finished episode
  double alpha = 0;        // entropy temperature
  double q_loss = 0;       // last critic loss (sum of both critics' mean squared errors)
};

struct SacResult {
  SacActor actor;                       // the best actor by evaluation return (the last one without evaluations)
  std::vector<double> episode_returns;  // training episodes
  std::vector<double> eval_returns;     // mean deterministic return at each evaluation
  int best_step = 0;                    // step of the kept actor
  double alpha = 0;                     // final temperature
};

// One loss of SAC with its gradient, for checks by finite differences. The
// batch is observations (B x obs), actions (B x act), rewards (B), next
// observations (B x obs), done flags (B, 1 = terminal) and standard normal
// noise (B x act) for the actions the actor samples.
struct SacBatch {
  MatrixF observations, actions, next_observations, noise;
  VectorF rewards, done;
};
struct SacNetworks {
  SacActor actor;
  Mlp q1, q2, q1_target, q2_target;  // (obs ++ action) -> 1, ReLU hidden layers
  float log_alpha = 0;
};
SacNetworks make_sac_networks(int observation_size, int action_size, int hidden, Rng& rng);

// mean_b (Q1 - y)^2 + mean_b (Q2 - y)^2, y = r + gamma (1 - d) (min Q_target(s', a') - alpha log pi(a'|s'))
// with a' sampled from the actor with noise `next_noise`; gradients into g1, g2 (added).
double sac_critic_loss(const SacNetworks& n, const SacBatch& b, const MatrixF& next_noise, double discount, VectorF* g1,
                       VectorF* g2);
// mean_b (alpha log pi(a|s) - min(Q1, Q2)(s, a)), a sampled with b.noise; gradient into g (added).
double sac_actor_loss(const SacNetworks& n, const SacBatch& b, VectorF* g);
// -mean_b log_alpha (log pi(a|s) + target_entropy) and its derivative in log_alpha.
double sac_temperature_loss(const SacNetworks& n, const SacBatch& b, double target_entropy, double* derivative);

SacResult train_sac(const env::Environment& env, const RewardFunction& reward, const SacOptions& options,
                    const std::function<void(const SacProgress&)>& on_progress = {});

}  // namespace psd::algo
