// Soft actor-critic, Haarnoja et al. (2018), "Soft Actor-Critic Algorithms and
// Applications" (automatic temperature), in the Spinning Up layout.
#include "psd/learn/sac.hpp"

#include <torch/torch.h>

#include <cmath>

#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"

namespace psd::learn {

void SacOptions::validate() const {
  if (total_steps < 1 || start_steps < 0 || update_after < 0 || batch_size < 1 || hidden < 1)
    throw InvalidArgument("SacOptions: step counts and sizes must be positive");
  if (eval_every < 0 || eval_episodes < 1) throw InvalidArgument("SacOptions: need eval_every >= 0 and eval_episodes >= 1");
  if (!(learning_rate > 0) || !(discount > 0 && discount <= 1) || !(polyak >= 0 && polyak < 1))
    throw InvalidArgument("SacOptions: need learning_rate > 0, discount in (0, 1], polyak in [0, 1)");
}

namespace {

torch::nn::Sequential mlp(int in, int hidden, int out) {
  return torch::nn::Sequential(torch::nn::Linear(in, hidden), torch::nn::ReLU(), torch::nn::Linear(hidden, hidden),
                               torch::nn::ReLU(), torch::nn::Linear(hidden, out));
}

struct ActorNet : torch::nn::Module {
  ActorNet(int obs, int act, int hidden)
      : body(register_module("body", torch::nn::Sequential(torch::nn::Linear(obs, hidden), torch::nn::ReLU(),
                                                           torch::nn::Linear(hidden, hidden), torch::nn::ReLU()))),
        mean(register_module("mean", torch::nn::Linear(hidden, act))),
        log_std(register_module("log_std", torch::nn::Linear(hidden, act))) {}
  // (action in [-1, 1], log probability) with the reparameterisation trick
  std::pair<torch::Tensor, torch::Tensor> sample(const torch::Tensor& obs, bool deterministic) {
    auto h = body->forward(obs);
    auto mu = mean->forward(h);
    auto ls = torch::clamp(log_std->forward(h), -20, 2);
    auto sd = torch::exp(ls);
    auto u = deterministic ? mu : mu + sd * torch::randn_like(mu);
    auto logp = (-0.5 * ((u - mu) / sd).pow(2) - ls - 0.5 * std::log(2 * M_PI)).sum(-1);
    // tanh correction, the numerically stable form
    logp -= (2 * (std::log(2.0) - u - torch::nn::functional::softplus(-2 * u))).sum(-1);
    return {torch::tanh(u), logp};
  }
  torch::nn::Sequential body;
  torch::nn::Linear mean, log_std;
};

}  // namespace

struct SacActor::Impl {
  std::shared_ptr<ActorNet> net;
};

SacActor::SacActor(int observation_size, int action_size, int hidden) : impl_(std::make_unique<Impl>()) {
  impl_->net = std::make_shared<ActorNet>(observation_size, action_size, hidden);
}
SacActor::~SacActor() = default;
SacActor::SacActor(SacActor&&) noexcept = default;
SacActor& SacActor::operator=(SacActor&&) noexcept = default;

void SacActor::act(const float* observation, float* action) const {
  torch::NoGradGuard no_grad;
  const auto n_obs = impl_->net->body[0]->as<torch::nn::Linear>()->options.in_features();
  auto obs = torch::from_blob(const_cast<float*>(observation), {1, n_obs}, torch::kFloat32);
  auto a = impl_->net->sample(obs, true).first.contiguous();
  std::copy(a.data_ptr<float>(), a.data_ptr<float>() + a.numel(), action);
}

void SacActor::save(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  torch::save(impl_->net, tmp);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw InputError(path, 0, 0, "cannot write the SAC actor");
}

SacActor SacActor::load(const std::string& path, int observation_size, int action_size, int hidden) {
  SacActor a(observation_size, action_size, hidden);
  try {
    torch::load(a.impl_->net, path);
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0, std::string("cannot load the SAC actor: ") + e.what());
  }
  return a;
}

SacResult train_sac(const env::Environment& env, const RewardFunction& reward, const SacOptions& o,
                    const std::function<void(const SacProgress&)>& on_progress) {
  o.validate();
  torch::manual_seed(o.seed);
  const int no = env.observation_size(), na = env.action_size();
  SacResult result{SacActor(no, na, o.hidden), {}, {}, 0};
  auto& actor = result.actor.impl().net;
  auto q1 = mlp(no + na, o.hidden, 1), q2 = mlp(no + na, o.hidden, 1);
  auto q1_target = mlp(no + na, o.hidden, 1), q2_target = mlp(no + na, o.hidden, 1);
  auto copy_params = [](torch::nn::Sequential& to, torch::nn::Sequential& from) {
    torch::NoGradGuard g;
    auto tp = to->parameters();
    auto fp = from->parameters();
    for (std::size_t i = 0; i < tp.size(); ++i) tp[i].copy_(fp[i]);
  };
  copy_params(q1_target, q1);
  copy_params(q2_target, q2);
  auto log_alpha = torch::zeros({1}, torch::requires_grad());
  const double target_entropy = -static_cast<double>(na);
  torch::optim::Adam actor_opt(actor->parameters(), o.learning_rate);
  std::vector<torch::Tensor> q_params = q1->parameters();
  for (auto& p : q2->parameters()) q_params.push_back(p);
  torch::optim::Adam q_opt(q_params, o.learning_rate);
  torch::optim::Adam alpha_opt({log_alpha}, o.learning_rate);

  // replay buffer
  const int capacity = o.total_steps;
  auto buf_obs = torch::zeros({capacity, no}), buf_act = torch::zeros({capacity, na}), buf_rew = torch::zeros({capacity}),
       buf_next = torch::zeros({capacity, no}), buf_done = torch::zeros({capacity});
  int size = 0;
  Rng rng(o.seed);
  auto state = env.new_state();
  std::vector<float> obs(no), next(no), action(na);
  std::vector<double> features(env.feature_names().size());
  std::uint64_t episode = 0;
  env.reset(*state, Rng::child(o.seed, episode).next_u64(), obs.data());
  double ep_return = 0;
  SacProgress progress;
  // deterministic evaluation; the best parameters are kept
  std::vector<torch::Tensor> best_params;
  double best_eval = -INFINITY;
  auto evaluate = [&](int step) {
    double total = 0;
    auto eval_state = env.new_state();
    std::vector<float> eo(no), ea(na);
    std::vector<double> ef(features.size());
    for (int e = 0; e < o.eval_episodes; ++e) {
      env.reset(*eval_state, Rng::child(o.seed ^ 0x5eedULL, static_cast<std::uint64_t>(e)).next_u64(), eo.data());
      for (int k = 0; k < env.max_steps(); ++k) {
        result.actor.act(eo.data(), ea.data());
        std::fill(ef.begin(), ef.end(), 0.0);
        std::vector<float> before_obs = eo;
        const env::StepOutcome out = env.step(*eval_state, ea.data(), eo.data(), ef.data());
        total += reward(before_obs.data(), ea.data(), ef.data());
        if (out.terminated || out.truncated) break;
      }
    }
    const double mean = total / o.eval_episodes;
    result.eval_returns.push_back(mean);
    if (mean > best_eval) {
      best_eval = mean;
      result.best_step = step;
      torch::NoGradGuard g;
      best_params.clear();
      for (const auto& p : actor->parameters()) best_params.push_back(p.detach().clone());
    }
  };
  for (int t = 0; t < o.total_steps; ++t) {
    if (t < o.start_steps) {
      for (int k = 0; k < na; ++k) action[k] = static_cast<float>(2 * rng.uniform() - 1);
    } else {
      torch::NoGradGuard g;
      auto a = actor->sample(torch::from_blob(obs.data(), {1, no}, torch::kFloat32), false).first.contiguous();
      std::copy(a.data_ptr<float>(), a.data_ptr<float>() + na, action.begin());
    }
    std::fill(features.begin(), features.end(), 0.0);
    const env::StepOutcome out = env.step(*state, action.data(), next.data(), features.data());
    const double r = reward(obs.data(), action.data(), features.data());
    ep_return += r;
    buf_obs[size].copy_(torch::from_blob(obs.data(), {no}, torch::kFloat32));
    buf_act[size].copy_(torch::from_blob(action.data(), {na}, torch::kFloat32));
    buf_rew[size] = r;
    buf_next[size].copy_(torch::from_blob(next.data(), {no}, torch::kFloat32));
    buf_done[size] = out.terminated ? 1.0f : 0.0f;  // truncation is not a terminal state
    ++size;
    obs = next;
    if (out.terminated || out.truncated) {
      result.episode_returns.push_back(ep_return);
      progress.last_return = ep_return;
      ep_return = 0;
      env.reset(*state, Rng::child(o.seed, ++episode).next_u64(), obs.data());
    }
    if (t < o.update_after) continue;
    // one gradient step per environment step
    auto idx = torch::randint(size, {o.batch_size}, torch::kLong);
    auto b_obs = buf_obs.index_select(0, idx), b_act = buf_act.index_select(0, idx), b_rew = buf_rew.index_select(0, idx),
         b_next = buf_next.index_select(0, idx), b_done = buf_done.index_select(0, idx);
    const auto alpha = log_alpha.exp().detach();
    torch::Tensor backup;
    {
      torch::NoGradGuard g;
      auto [a2, logp2] = actor->sample(b_next, false);
      auto in2 = torch::cat({b_next, a2}, 1);
      auto q_t = torch::min(q1_target->forward(in2), q2_target->forward(in2)).squeeze(1);
      backup = b_rew + o.discount * (1 - b_done) * (q_t - alpha * logp2);
    }
    auto in = torch::cat({b_obs, b_act}, 1);
    auto q_loss = (q1->forward(in).squeeze(1) - backup).pow(2).mean() + (q2->forward(in).squeeze(1) - backup).pow(2).mean();
    q_opt.zero_grad();
    q_loss.backward();
    q_opt.step();
    auto [a_pi, logp_pi] = actor->sample(b_obs, false);
    auto in_pi = torch::cat({b_obs, a_pi}, 1);
    auto q_pi = torch::min(q1->forward(in_pi), q2->forward(in_pi)).squeeze(1);
    auto actor_loss = (alpha * logp_pi - q_pi).mean();
    actor_opt.zero_grad();
    actor_loss.backward();
    actor_opt.step();
    auto alpha_loss = -(log_alpha * (logp_pi.detach() + target_entropy)).mean();
    alpha_opt.zero_grad();
    alpha_loss.backward();
    alpha_opt.step();
    {
      torch::NoGradGuard g;
      auto update = [&](torch::nn::Sequential& target, torch::nn::Sequential& online) {
        auto tp = target->parameters();
        auto op = online->parameters();
        for (std::size_t i = 0; i < tp.size(); ++i) tp[i].mul_(o.polyak).add_(op[i], 1 - o.polyak);
      };
      update(q1_target, q1);
      update(q2_target, q2);
    }
    progress.step = t + 1;
    progress.alpha = alpha.item<float>();
    if (o.eval_every > 0 && (t + 1) % o.eval_every == 0) evaluate(t + 1);
    if (on_progress && (t + 1) % 500 == 0) on_progress(progress);
  }
  if (!best_params.empty()) {
    torch::NoGradGuard g;
    auto params = actor->parameters();
    for (std::size_t i = 0; i < params.size(); ++i) params[i].copy_(best_params[i]);
  }
  return result;
}

}  // namespace psd::learn
