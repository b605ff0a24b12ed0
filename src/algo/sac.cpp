// Soft actor-critic, Haarnoja et al. (2018), "Soft Actor-Critic Algorithms and
// Applications" (automatic temperature), in the Spinning Up layout, with the
// backward passes written out on psd's dense layers.
#include "psd/algo/sac.hpp"

#include "common/checkpoint.hpp"
#include "common/softplus.hpp"
#include "common/model_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <thread>
#include <utility>

#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/core/parallel.hpp"

namespace psd::algo {

void SacOptions::validate() const {
  if (total_steps < 1 || start_steps < 0 || update_after < 0 || update_after > total_steps)
    throw InvalidArgument("SacOptions: need total_steps >= 1, start_steps >= 0 and 0 <= update_after <= total_steps");
  if (batch_size < 1 || hidden < 1 || buffer_size < 0 || jobs < 0)
    throw InvalidArgument("SacOptions: need batch_size >= 1, hidden >= 1, buffer_size >= 0 and jobs >= 0");
  if (eval_every < 0 || eval_episodes < 1) throw InvalidArgument("SacOptions: need eval_every >= 0 and eval_episodes >= 1");
  if (!(learning_rate > 0) || !(discount > 0 && discount <= 1) || !(polyak >= 0 && polyak < 1))
    throw InvalidArgument("SacOptions: need learning_rate > 0, discount in (0, 1], polyak in [0, 1)");
  if (checkpoint_every < 0) throw InvalidArgument("SacOptions: need checkpoint_every >= 0");
  if (checkpoint_every > 0 && checkpoint_path.empty()) throw InvalidArgument("SacOptions: checkpoint_every > 0 needs a checkpoint_path");
}

namespace {

constexpr float kLogStdMin = -20, kLogStdMax = 2;
const float kHalfLog2Pi = static_cast<float>(0.5 * std::log(2 * std::numbers::pi));
const float kLog2 = static_cast<float>(std::numbers::ln2);

// Reusable buffers of one actor pass: the squashed actions, their log
// probabilities and the standard deviations (for the backward pass).
struct ActorPass {
  MlpWorkspace ws;
  MatrixF action, sd;
  VectorF logp;
};

// Forward the actor on obs and squash mean + sd * noise: pass.action (B x na),
// pass.logp (B), pass.sd (B x na).
void actor_sample(const SacActor& actor, const Eigen::Ref<const MatrixF>& obs, const Eigen::Ref<const MatrixF>& noise,
                  ActorPass& pass) {
  const Eigen::Map<MatrixF> head = actor.net().forward(actor.parameters().data(), obs, pass.ws);
  const auto rows = obs.rows();
  const int na = actor.action_size();
  pass.action.resize(rows, na);
  pass.sd.resize(rows, na);
  pass.logp.resize(rows);
  for (Eigen::Index b = 0; b < rows; ++b) {
    float logp = 0;
    for (int k = 0; k < na; ++k) {
      const float ls = std::clamp(head(b, na + k), kLogStdMin, kLogStdMax);
      const float sd = std::exp(ls), eps = noise(b, k), u = head(b, k) + sd * eps;
      pass.sd(b, k) = sd;
      pass.action(b, k) = std::tanh(u);
      // Gaussian density of u, then log |d tanh(u) / du| = 2 (log 2 - u - softplus(-2u))
      logp += -0.5f * eps * eps - ls - kHalfLog2Pi - 2 * (kLog2 - u - softplus(-2 * u));
    }
    pass.logp[b] = logp;
  }
}

// Given dL/d(action) (B x na) and the coefficient c of sum_b logp_b in L,
// the gradient of L with respect to the actor's parameters (added into grad).
// With the noise held fixed: d logp / du = 2 tanh(u), du/dmean = 1,
// du/dlog_std = sd * noise, and the Gaussian term adds -1 per log std.
void actor_backward(const SacActor& actor, const Eigen::Ref<const MatrixF>& noise, const Eigen::Ref<const MatrixF>& dl_da,
                    float c, ActorPass& pass, float* grad) {
  const auto rows = dl_da.rows();
  const int na = actor.action_size();
  const Eigen::Map<const MatrixF> head(pass.ws.activations.back().data(), rows, 2 * na);
  if (pass.ws.grad_out.size() < static_cast<std::size_t>(rows * 2 * na)) pass.ws.grad_out.resize(static_cast<std::size_t>(rows * 2 * na));
  Eigen::Map<MatrixF> g(pass.ws.grad_out.data(), rows, 2 * na);
  for (Eigen::Index b = 0; b < rows; ++b)
    for (int k = 0; k < na; ++k) {
      const float a = pass.action(b, k);
      const float du = dl_da(b, k) * (1 - a * a) + c * 2 * a;
      const float raw = head(b, na + k);
      g(b, k) = du;
      g(b, na + k) = raw >= kLogStdMin && raw <= kLogStdMax ? du * pass.sd(b, k) * noise(b, k) - c : 0.0f;
    }
  actor.net().backward(actor.parameters().data(), rows, pass.ws, grad);
}

// Two lanes of work: both(a, b) runs a() on the calling thread and b() on
// one persistent helper thread (or both in turn without the helper). The
// work of each lane is fixed, so results do not depend on the thread count.
// The helper spins (about a millisecond), then sleeps on an atomic (a
// futex): starting a thread per call, or sleeping at once, cost more than
// the work it shared.
class TwoLanes {
 public:
  explicit TwoLanes(bool helper) {
    if (helper) thread_ = std::thread([this] { loop(); });
  }
  ~TwoLanes() {
    if (!thread_.joinable()) return;
    state_.store(kStop, std::memory_order_release);
    state_.notify_one();
    thread_.join();
  }
  TwoLanes(const TwoLanes&) = delete;
  TwoLanes& operator=(const TwoLanes&) = delete;

  template <class A, class B>
  void both(const A& a, const B& b) {
    if (!thread_.joinable()) {
      a();
      b();
      return;
    }
    task_ = [](const void* c) { (*static_cast<const B*>(c))(); };
    context_ = &b;
    state_.store(kPosted, std::memory_order_release);
    state_.notify_one();
    std::exception_ptr mine;
    try {
      a();
    } catch (...) {
      mine = std::current_exception();
    }
    await(kDone);
    state_.store(kIdle, std::memory_order_relaxed);
    if (mine) std::rethrow_exception(mine);
    if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
  }

 private:
  enum : int { kIdle, kPosted, kDone, kStop };
  // until state_ is `want` (or, for the helper, kStop): spin, then sleep
  int await(int want) {
    int s = state_.load(std::memory_order_acquire);
    for (int i = 0; i < 400000 && s != want && s != kStop; ++i) s = state_.load(std::memory_order_acquire);
    while (s != want && s != kStop) {
      state_.wait(s, std::memory_order_acquire);
      s = state_.load(std::memory_order_acquire);
    }
    return s;
  }
  void loop() {
    while (await(kPosted) != kStop) {
      try {
        task_(context_);
      } catch (...) {
        failure_ = std::current_exception();
      }
      state_.store(kDone, std::memory_order_release);
      state_.notify_one();
    }
  }
  std::atomic<int> state_{kIdle};
  void (*task_)(const void*) = nullptr;
  const void* context_ = nullptr;
  std::exception_ptr failure_;
  std::thread thread_;
};

// The actor's batch work is split into two fixed halves of the rows (so that
// two threads can share it and one thread gives the same numbers).
struct ActorHalves {
  ActorPass half[2];
  MatrixF action;  // B x na, both halves
  VectorF logp;    // B
  VectorF grad[2];
  Eigen::Index split = 0;
};

void sample_halves(const SacActor& actor, const Eigen::Ref<const MatrixF>& obs, const Eigen::Ref<const MatrixF>& noise,
                   TwoLanes& lanes, ActorHalves& h) {
  const auto rows = obs.rows();
  h.split = rows / 2;
  const Eigen::Index sizes[2] = {h.split, rows - h.split};
  auto run = [&](int k) {
    const Eigen::Index first = k == 0 ? 0 : h.split;
    if (sizes[k] > 0) actor_sample(actor, obs.middleRows(first, sizes[k]), noise.middleRows(first, sizes[k]), h.half[k]);
  };
  lanes.both([&] { run(0); }, [&] { run(1); });
  h.action.resize(rows, actor.action_size());
  h.logp.resize(rows);
  for (int k = 0; k < 2; ++k) {
    if (sizes[k] == 0) continue;
    const Eigen::Index first = k == 0 ? 0 : h.split;
    h.action.middleRows(first, sizes[k]) = h.half[k].action;
    h.logp.segment(first, sizes[k]) = h.half[k].logp;
  }
}

// grad += the parameter gradient of both halves (half 0's, then half 1's)
void backward_halves(const SacActor& actor, const Eigen::Ref<const MatrixF>& noise, const MatrixF& dl_da, float c, TwoLanes& lanes,
                     ActorHalves& h, VectorF& grad) {
  const auto rows = dl_da.rows();
  const Eigen::Index sizes[2] = {h.split, rows - h.split};
  auto run = [&](int k) {
    h.grad[k].setZero(actor.parameters().size());
    if (sizes[k] == 0) return;
    const Eigen::Index first = k == 0 ? 0 : h.split;
    actor_backward(actor, noise.middleRows(first, sizes[k]), dl_da.middleRows(first, sizes[k]), c, h.half[k], h.grad[k].data());
  };
  lanes.both([&] { run(0); }, [&] { run(1); });
  grad += h.grad[0];
  grad += h.grad[1];
}

// The buffers of one gradient step; sized on first use, reused after.
struct StepScratch {
  ActorHalves next, now;
  MlpWorkspace w1, w2;
  MatrixF qin, gq1, gq2, dq1, dq2, dl_da;
  VectorF backup;
  double loss1 = 0, loss2 = 0;
};

void concat(const Eigen::Ref<const MatrixF>& obs, const MatrixF& act, MatrixF& out) {
  out.resize(obs.rows(), obs.cols() + act.cols());
  out.leftCols(obs.cols()) = obs;
  out.rightCols(act.cols()) = act;
}

// y = r + gamma (1 - d) (min Q_target(s', a') - alpha log pi(a'|s')) into s.backup
void critic_backup(const SacNetworks& n, const SacBatch& b, const Eigen::Ref<const MatrixF>& next_noise, double discount,
                   TwoLanes& lanes, StepScratch& s) {
  sample_halves(n.actor, b.next_observations, next_noise, lanes, s.next);
  concat(b.next_observations, s.next.action, s.qin);
  lanes.both([&] { n.q1_target.forward(s.qin, s.w1); }, [&] { n.q2_target.forward(s.qin, s.w2); });
  const auto rows = s.qin.rows();
  const Eigen::Map<const VectorF> q1(s.w1.activations.back().data(), rows), q2(s.w2.activations.back().data(), rows);
  const float alpha = std::exp(n.log_alpha), gamma = static_cast<float>(discount);
  s.backup = b.rewards.array() + gamma * (1.0f - b.done.array()) * (q1.array().min(q2.array()) - alpha * s.next.logp.array());
}

// mean (Q - y)^2 for one critic on s.qin, gradient into grad
double critic_loss(const Mlp& q, const StepScratch& s, MlpWorkspace& ws, MatrixF& gout, VectorF* grad) {
  const auto out = q.forward(s.qin, ws);
  const auto rows = s.qin.rows();
  gout.resize(rows, 1);
  gout.col(0) = out.col(0) - s.backup;
  const double loss = gout.squaredNorm() / static_cast<double>(rows);
  if (grad) {
    gout *= 2.0f / static_cast<float>(rows);
    q.backward(gout, ws, *grad);
  }
  return loss;
}

double critic_losses(const SacNetworks& n, const SacBatch& b, const Eigen::Ref<const MatrixF>& next_noise, double discount,
                     TwoLanes& lanes, StepScratch& s, VectorF* g1, VectorF* g2) {
  critic_backup(n, b, next_noise, discount, lanes, s);
  concat(b.observations, b.actions, s.qin);
  lanes.both([&] { s.loss1 = critic_loss(n.q1, s, s.w1, s.gq1, g1); }, [&] { s.loss2 = critic_loss(n.q2, s, s.w2, s.gq2, g2); });
  return s.loss1 + s.loss2;
}

// mean (alpha logp - min(Q1, Q2)); leaves the sampled log probabilities in s.now.logp
double actor_loss(const SacNetworks& n, const SacBatch& b, TwoLanes& lanes, StepScratch& s, VectorF* grad) {
  sample_halves(n.actor, b.observations, b.noise, lanes, s.now);
  concat(b.observations, s.now.action, s.qin);
  lanes.both([&] { n.q1.forward(s.qin, s.w1); }, [&] { n.q2.forward(s.qin, s.w2); });
  const auto rows = s.qin.rows();
  const Eigen::Map<const VectorF> q1(s.w1.activations.back().data(), rows), q2(s.w2.activations.back().data(), rows);
  const float alpha = std::exp(n.log_alpha), inv_b = 1.0f / static_cast<float>(rows);
  const double loss = (alpha * s.now.logp.array() - q1.array().min(q2.array())).cast<double>().mean();
  if (!grad) return loss;
  // the minimum passes the gradient to the critic that attains it
  s.gq1.resize(rows, 1);
  s.gq2.resize(rows, 1);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const bool first = q1[r] <= q2[r];
    s.gq1(r, 0) = first ? -inv_b : 0.0f;
    s.gq2(r, 0) = first ? 0.0f : -inv_b;
  }
  s.dq1.resize(rows, s.qin.cols());
  s.dq2.resize(rows, s.qin.cols());
  lanes.both([&] { n.q1.backward_input(s.gq1, s.w1, s.dq1.data()); }, [&] { n.q2.backward_input(s.gq2, s.w2, s.dq2.data()); });
  const int na = n.actor.action_size();
  s.dl_da = s.dq1.rightCols(na) + s.dq2.rightCols(na);
  backward_halves(n.actor, b.noise, s.dl_da, alpha * inv_b, lanes, s.now, *grad);
  return loss;
}

}  // namespace

SacActor::SacActor(int observation_size, int action_size, int hidden, Rng& rng)
    : net_(mlp_sizes(observation_size, {hidden, hidden}, 2 * action_size), Activation::kRelu),
      params_(VectorF::Zero(net_.num_parameters())) {
  net_.initialise(params_.data(), rng);
}

void SacActor::act(const float* observation, float* action, MlpWorkspace& ws) const {
  const Eigen::Map<const MatrixF> obs(observation, 1, observation_size());
  const Eigen::Map<MatrixF> head = net_.forward(params_.data(), obs, ws);
  for (int k = 0; k < action_size(); ++k) action[k] = std::tanh(head(0, k));
}

void SacActor::sample(const float* observation, float* action, Rng& rng, MlpWorkspace& ws) const {
  const Eigen::Map<const MatrixF> obs(observation, 1, observation_size());
  const Eigen::Map<MatrixF> head = net_.forward(params_.data(), obs, ws);
  const int na = action_size();
  for (int k = 0; k < na; ++k) {
    const float sd = std::exp(std::clamp(head(0, na + k), kLogStdMin, kLogStdMax));
    action[k] = std::tanh(head(0, k) + sd * static_cast<float>(rng.normal()));
  }
}

void SacActor::act(const float* observation, float* action) const {
  MlpWorkspace ws;
  act(observation, action, ws);
}

std::string SacActor::to_json() const { return layers_json("psd-sac-actor-1", net_, params_.data()).dump(); }

SacActor SacActor::from_json(const std::string& text) {
  const nlohmann::json j = parse_model_json(text, "SAC actor file", "psd-sac-actor-1");
  SacActor a;
  a.net_ = read_layers(j, "SAC actor file", a.params_);
  if (a.net_.output_size() % 2 != 0)
    throw InvalidArgument("SAC actor file: the last layer size must be 2 * action_size (means, then log standard deviations)");
  return a;
}

void SacActor::save(const std::string& path) const { write_file_atomic(path, to_json()); }

SacActor SacActor::load(const std::string& path) {
  const std::string text = read_file(path);
  try {
    return from_json(text);
  } catch (const InvalidArgument& e) {
    throw InputError(path, 0, 0, e.what());
  }
}

SacNetworks make_sac_networks(int observation_size, int action_size, int hidden, Rng& rng) {
  SacActor actor(observation_size, action_size, hidden, rng);
  const auto sizes = mlp_sizes(observation_size + action_size, {hidden, hidden}, 1);
  Mlp q1(sizes, rng, Activation::kRelu), q2(sizes, rng, Activation::kRelu);
  return {std::move(actor), q1, q2, q1, q2, 0.0f};
}

double sac_critic_loss(const SacNetworks& n, const SacBatch& b, const MatrixF& next_noise, double discount, VectorF* g1,
                       VectorF* g2) {
  StepScratch s;
  TwoLanes lanes(false);
  return critic_losses(n, b, next_noise, discount, lanes, s, g1, g2);
}

double sac_actor_loss(const SacNetworks& n, const SacBatch& b, VectorF* g) {
  StepScratch s;
  TwoLanes lanes(false);
  return actor_loss(n, b, lanes, s, g);
}

double sac_temperature_loss(const SacNetworks& n, const SacBatch& b, double target_entropy, double* derivative) {
  ActorPass pass;
  actor_sample(n.actor, b.observations, b.noise, pass);
  const double mean = pass.logp.cast<double>().mean() + target_entropy;
  if (derivative) *derivative = -mean;
  return -static_cast<double>(n.log_alpha) * mean;
}

namespace {

// Transitions (s, a, r, s', done), overwritten oldest first once full.
struct ReplayBuffer {
  ReplayBuffer(int capacity, int no, int na)
      : obs(capacity, no), act(capacity, na), next(capacity, no), rew(capacity), done(capacity) {}
  void add(const float* o, const float* a, double r, const float* o2, bool terminal) {
    obs.row(head) = Eigen::Map<const Eigen::RowVectorXf>(o, obs.cols());
    act.row(head) = Eigen::Map<const Eigen::RowVectorXf>(a, act.cols());
    next.row(head) = Eigen::Map<const Eigen::RowVectorXf>(o2, next.cols());
    rew[head] = static_cast<float>(r);
    done[head] = terminal ? 1.0f : 0.0f;
    head = (head + 1) % static_cast<int>(rew.size());
    size = std::min(size + 1, static_cast<int>(rew.size()));
  }
  // a uniform minibatch with fresh standard normal noise for the actor's samples
  void sample(Rng& rng, SacBatch& b, MatrixF& next_noise) const {
    for (Eigen::Index r = 0; r < b.rewards.size(); ++r) {
      const auto i = static_cast<Eigen::Index>(rng.uniform_int(static_cast<std::uint64_t>(size)));
      b.observations.row(r) = obs.row(i);
      b.actions.row(r) = act.row(i);
      b.next_observations.row(r) = next.row(i);
      b.rewards[r] = rew[i];
      b.done[r] = done[i];
    }
    for (Eigen::Index r = 0; r < b.noise.rows(); ++r)
      for (Eigen::Index k = 0; k < b.noise.cols(); ++k) {
        b.noise(r, k) = static_cast<float>(rng.normal());
        next_noise(r, k) = static_cast<float>(rng.normal());
      }
  }
  MatrixF obs, act, next;
  VectorF rew, done;
  int head = 0, size = 0;
};

// Mean return of deterministic episodes, seeded apart from training.
double evaluate_actor(const env::Environment& env, const RewardFunction& reward, const SacActor& actor, const SacOptions& o,
                      MlpWorkspace& ws) {
  const int no = env.observation_size(), na = env.action_size();
  auto state = env.new_state();
  std::vector<float> obs(no), before(no), action(na);
  std::vector<double> features(env.feature_names().size());
  double total = 0;
  for (int e = 0; e < o.eval_episodes; ++e) {
    env.reset(*state, Rng::child(o.seed ^ 0x5eedULL, static_cast<std::uint64_t>(e)).next_u64(), obs.data());
    for (int k = 0; k < env.max_steps(); ++k) {
      actor.act(obs.data(), action.data(), ws);
      std::fill(features.begin(), features.end(), 0.0);
      before = obs;
      const env::StepOutcome out = env.step(*state, action.data(), obs.data(), features.data());
      total += reward(before.data(), action.data(), features.data());
      if (out.terminated || out.truncated) break;
    }
  }
  return total / o.eval_episodes;
}

}  // namespace

namespace {

constexpr const char* kSacCheckpointFormat = "psd-sac-checkpoint-1";

// The options that decide the numbers (jobs and the checkpoint settings do not).
nlohmann::json numeric_options(const SacOptions& o) {
  return {{"total_steps", o.total_steps}, {"start_steps", o.start_steps},     {"update_after", o.update_after},
          {"batch_size", o.batch_size},   {"hidden", o.hidden},               {"buffer_size", o.buffer_size},
          {"learning_rate", o.learning_rate}, {"discount", o.discount},       {"polyak", o.polyak},
          {"eval_every", o.eval_every},   {"eval_episodes", o.eval_episodes}, {"seed", o.seed}};
}

// Everything train_sac changes as it goes; a checkpoint is this, in JSON.
struct SacState {
  SacState(SacNetworks networks, double lr, int capacity, int no, int na)
      : n(std::move(networks)),
        actor_opt(static_cast<int>(n.actor.parameters().size()), lr),
        q1_opt(n.q1.num_parameters(), lr),
        q2_opt(n.q2.num_parameters(), lr),
        alpha_opt(1, lr),
        buffer(capacity, no, na) {}
  SacNetworks n;
  Adam actor_opt, q1_opt, q2_opt, alpha_opt;
  ReplayBuffer buffer;
  int step = 0;               // environment steps done
  std::uint64_t episode = 0;  // the episode under way (its reset seed is Rng::child(seed, episode))
  double last_return = 0, q_loss = 0;
  std::vector<double> episode_returns, eval_returns;
  int best_step = 0;
  VectorF best_params;
};

// rows [0, size) of a replay matrix, row after row
std::vector<float> buffer_rows(const MatrixF& m, int size) {
  return {m.data(), m.data() + static_cast<std::ptrdiff_t>(size) * m.cols()};
}
void read_buffer_rows(const nlohmann::json& j, MatrixF& m, int size) {
  const auto v = j.get<std::vector<float>>();
  if (v.size() != static_cast<std::size_t>(size) * static_cast<std::size_t>(m.cols()))
    throw InvalidArgument("the replay buffer has another size");
  std::copy(v.begin(), v.end(), m.data());
}
void read_same_size(const nlohmann::json& j, VectorF& into, const char* what) {
  VectorF v = checkpoint::vector_f(j);
  if (v.size() != into.size()) throw InvalidArgument(std::string(what) + " has another size");
  into = std::move(v);
}

void write_sac_checkpoint(const std::string& path, const SacOptions& o, const SacState& s, const Rng& rng, bool finished) {
  using checkpoint::to_std;
  const ReplayBuffer& b = s.buffer;
  nlohmann::json j;
  j["format"] = kSacCheckpointFormat;
  j["options"] = numeric_options(o);
  j["finished"] = finished;
  j["step"] = s.step;
  j["episode"] = s.episode;
  j["rng"] = rng.state();
  j["actor"] = to_std(s.n.actor.parameters());
  j["q1"] = to_std(s.n.q1.parameters());
  j["q2"] = to_std(s.n.q2.parameters());
  j["q1_target"] = to_std(s.n.q1_target.parameters());
  j["q2_target"] = to_std(s.n.q2_target.parameters());
  j["log_alpha"] = s.n.log_alpha;
  j["actor_adam"] = checkpoint::adam_json(s.actor_opt);
  j["q1_adam"] = checkpoint::adam_json(s.q1_opt);
  j["q2_adam"] = checkpoint::adam_json(s.q2_opt);
  j["alpha_adam"] = checkpoint::adam_json(s.alpha_opt);
  j["buffer"] = {{"head", b.head},
                 {"size", b.size},
                 {"observations", buffer_rows(b.obs, b.size)},
                 {"actions", buffer_rows(b.act, b.size)},
                 {"next_observations", buffer_rows(b.next, b.size)},
                 {"rewards", std::vector<float>(b.rew.data(), b.rew.data() + b.size)},
                 {"done", std::vector<float>(b.done.data(), b.done.data() + b.size)}};
  j["last_return"] = s.last_return;
  j["q_loss"] = s.q_loss;
  j["episode_returns"] = s.episode_returns;
  j["eval_returns"] = s.eval_returns;
  j["best_step"] = s.best_step;
  j["best_actor"] = to_std(s.best_params);
  write_file_atomic(path, j.dump());
}

// Restores s and rng from the checkpoint at path; returns whether it is the
// final one. InputError naming the file for anything that does not fit o.
bool read_sac_checkpoint(const std::string& path, const SacOptions& o, SacState& s, Rng& rng) {
  const nlohmann::json j = checkpoint::read_file(path, kSacCheckpointFormat);
  try {
    const nlohmann::json want = numeric_options(o), have = j.at("options");
    for (const auto& [key, value] : want.items())
      if (!have.contains(key) || have.at(key) != value)
        throw InvalidArgument(fmt::format("written with {} {}, this run has {}", key, have.contains(key) ? have.at(key).dump() : "unset",
                                          value.dump()));
    const int step = static_cast<int>(checked_integer(j.at("step"), "step", std::numeric_limits<int>::min(), std::numeric_limits<int>::max())),
              head = static_cast<int>(checked_integer(j.at("buffer").at("head"), "the buffer head", std::numeric_limits<int>::min(), std::numeric_limits<int>::max())),
              size = static_cast<int>(checked_integer(j.at("buffer").at("size"), "the buffer size", std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
    const int capacity = static_cast<int>(s.buffer.rew.size());
    const bool finished = j.at("finished").get<bool>();
    if (step < 0 || step > o.total_steps || (finished && step != o.total_steps))
      throw InvalidArgument(fmt::format("step {} is outside 0..{}", step, o.total_steps));
    if (size < 0 || size > capacity || size > step || head < 0 || head >= capacity || (size < capacity && head != size))
      throw InvalidArgument("the replay buffer's cursor does not fit its capacity");
    rng.set_state(j.at("rng").get<std::string>());
    read_same_size(j.at("actor"), s.n.actor.parameters(), "the actor");
    read_same_size(j.at("q1"), s.n.q1.parameters(), "critic q1");
    read_same_size(j.at("q2"), s.n.q2.parameters(), "critic q2");
    read_same_size(j.at("q1_target"), s.n.q1_target.parameters(), "target q1");
    read_same_size(j.at("q2_target"), s.n.q2_target.parameters(), "target q2");
    s.n.log_alpha = j.at("log_alpha").get<float>();
    checkpoint::read_adam(j.at("actor_adam"), s.actor_opt);
    checkpoint::read_adam(j.at("q1_adam"), s.q1_opt);
    checkpoint::read_adam(j.at("q2_adam"), s.q2_opt);
    checkpoint::read_adam(j.at("alpha_adam"), s.alpha_opt);
    const nlohmann::json& b = j.at("buffer");
    read_buffer_rows(b.at("observations"), s.buffer.obs, size);
    read_buffer_rows(b.at("actions"), s.buffer.act, size);
    read_buffer_rows(b.at("next_observations"), s.buffer.next, size);
    const auto rewards = b.at("rewards").get<std::vector<float>>(), done = b.at("done").get<std::vector<float>>();
    if (rewards.size() != static_cast<std::size_t>(size) || done.size() != static_cast<std::size_t>(size))
      throw InvalidArgument("the replay buffer has another size");
    std::copy(rewards.begin(), rewards.end(), s.buffer.rew.data());
    std::copy(done.begin(), done.end(), s.buffer.done.data());
    s.buffer.head = head;
    s.buffer.size = size;
    s.step = step;
    s.episode = static_cast<std::uint64_t>(checked_integer(j.at("episode"), "episode", 0, std::numeric_limits<long long>::max()));
    s.last_return = j.at("last_return").get<double>();
    s.q_loss = j.at("q_loss").get<double>();
    s.episode_returns = j.at("episode_returns").get<std::vector<double>>();
    s.eval_returns = j.at("eval_returns").get<std::vector<double>>();
    if (o.eval_every > 0 && s.eval_returns.size() != static_cast<std::size_t>(step / o.eval_every))
      throw InvalidArgument("the number of evaluations does not fit the step");
    s.best_step = static_cast<int>(checked_integer(j.at("best_step"), "best_step", 0, o.total_steps));
    read_same_size(j.at("best_actor"), s.best_params, "the best actor");
    return finished;
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0, e.what());
  }
}

// the best evaluation so far (the first of equal ones), -inf before any
double best_of(const std::vector<double>& evals) {
  double best = -INFINITY;
  for (double e : evals) best = std::max(best, e);
  return best;
}

}  // namespace

SacResult train_sac(const env::Environment& env, const RewardFunction& reward, const SacOptions& o,
                    const std::function<void(const SacProgress&)>& on_progress) {
  o.validate();
  const int no = env.observation_size(), na = env.action_size(), bs = o.batch_size;
  TwoLanes lanes(resolve_jobs(o.jobs) >= 2);
  Rng rng(o.seed);  // initial weights, exploration, minibatches and the actor's noise, in that order of use
  SacState st(make_sac_networks(no, na, o.hidden, rng), o.learning_rate, o.buffer_size > 0 ? o.buffer_size : o.total_steps, no, na);
  SacNetworks& n = st.n;
  st.best_params = n.actor.parameters();
  VectorF g_actor(n.actor.parameters().size()), g1(n.q1.num_parameters()), g2(n.q2.num_parameters());
  VectorF log_alpha = VectorF::Zero(1), g_alpha(1);
  const double target_entropy = -static_cast<double>(na);
  const bool finished = !o.resume_from.empty() && read_sac_checkpoint(o.resume_from, o, st, rng);

  SacBatch batch{MatrixF(bs, no), MatrixF(bs, na), MatrixF(bs, no), MatrixF(bs, na), VectorF(bs), VectorF(bs)};
  MatrixF next_noise(bs, na), one_noise(1, na);
  StepScratch scratch;
  ActorPass act_pass;
  MlpWorkspace eval_ws;

  double best_eval = best_of(st.eval_returns);
  auto state = env.new_state();
  std::vector<float> obs(no), next(no), action(na);
  std::vector<double> features(env.feature_names().size());
  // a checkpoint lies on an episode boundary, so the episode restarts from its seed
  if (!finished) env.reset(*state, Rng::child(o.seed, st.episode).next_u64(), obs.data());
  double ep_return = 0;
  SacProgress progress;
  progress.total_steps = o.total_steps;
  progress.last_return = st.last_return;
  progress.q_loss = st.q_loss;
  const auto next_checkpoint_after = [&](int done) { return o.checkpoint_every > 0 ? (done / o.checkpoint_every + 1) * o.checkpoint_every : 0; };
  int next_checkpoint = next_checkpoint_after(st.step);
  for (int t = finished ? o.total_steps : st.step; t < o.total_steps; ++t) {
    // act: uniform at first, then a sample of the actor
    if (t < o.start_steps) {
      for (int k = 0; k < na; ++k) action[k] = static_cast<float>(2 * rng.uniform() - 1);
    } else {
      for (int k = 0; k < na; ++k) one_noise(0, k) = static_cast<float>(rng.normal());
      actor_sample(n.actor, Eigen::Map<const MatrixF>(obs.data(), 1, no), one_noise, act_pass);
      for (int k = 0; k < na; ++k) action[k] = act_pass.action(0, k);
    }
    std::fill(features.begin(), features.end(), 0.0);
    const env::StepOutcome out = env.step(*state, action.data(), next.data(), features.data());
    const double r = reward(obs.data(), action.data(), features.data());
    ep_return += r;
    st.buffer.add(obs.data(), action.data(), r, next.data(), out.terminated);  // truncation is not a terminal state
    obs = next;
    const bool episode_ended = out.terminated || out.truncated;
    if (episode_ended) {
      st.episode_returns.push_back(ep_return);
      st.last_return = progress.last_return = ep_return;
      ep_return = 0;
      env.reset(*state, Rng::child(o.seed, ++st.episode).next_u64(), obs.data());
    }
    if (t >= o.update_after) {
      st.buffer.sample(rng, batch, next_noise);
      // critics, then the actor on the updated critics, then the temperature with the actor's log probabilities
      lanes.both([&] { g1.setZero(); }, [&] { g2.setZero(); });
      st.q_loss = progress.q_loss = critic_losses(n, batch, next_noise, o.discount, lanes, scratch, &g1, &g2);
      lanes.both([&] { st.q1_opt.step(n.q1.parameters(), g1); }, [&] { st.q2_opt.step(n.q2.parameters(), g2); });
      g_actor.setZero();
      actor_loss(n, batch, lanes, scratch, &g_actor);
      st.actor_opt.step(n.actor.parameters(), g_actor);
      g_alpha[0] = static_cast<float>(-(scratch.now.logp.cast<double>().mean() + target_entropy));
      log_alpha[0] = n.log_alpha;
      st.alpha_opt.step(log_alpha, g_alpha);
      n.log_alpha = log_alpha[0];
      // Polyak averaging of the targets
      const auto p = static_cast<float>(o.polyak);
      lanes.both([&] { n.q1_target.parameters() = p * n.q1_target.parameters() + (1 - p) * n.q1.parameters(); },
                 [&] { n.q2_target.parameters() = p * n.q2_target.parameters() + (1 - p) * n.q2.parameters(); });
    }
    st.step = t + 1;
    progress.step = t + 1;
    progress.alpha = std::exp(n.log_alpha);
    if (o.eval_every > 0 && (t + 1) % o.eval_every == 0) {
      const double mean = evaluate_actor(env, reward, n.actor, o, eval_ws);
      st.eval_returns.push_back(mean);
      if (mean > best_eval) {
        best_eval = mean;
        st.best_step = t + 1;
        st.best_params = n.actor.parameters();
      }
    }
    if (next_checkpoint > 0 && episode_ended && st.step >= next_checkpoint && st.step < o.total_steps) {
      write_sac_checkpoint(o.checkpoint_path, o, st, rng, false);
      next_checkpoint = next_checkpoint_after(st.step);
    }
    if (on_progress && ((t + 1) % 500 == 0 || t + 1 == o.total_steps)) on_progress(progress);
  }
  if (!o.checkpoint_path.empty() && !finished) write_sac_checkpoint(o.checkpoint_path, o, st, rng, true);
  SacResult result{n.actor, std::move(st.episode_returns), std::move(st.eval_returns), st.best_step, std::exp(n.log_alpha)};
  if (best_eval > -INFINITY) result.actor.parameters() = st.best_params;
  return result;
}

}  // namespace psd::algo
