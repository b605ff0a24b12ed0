// GAIL (Ho & Ermon 2016) with a PPO policy step, and RAIL's CVaR term
// (Santara et al. 2018).
#include "psd/algo/gail.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "common/checkpoint.hpp"
#include "common/model_json.hpp"
#include "common/softplus.hpp"
#include "common/iteration_loop.hpp"
#include "psd/core/file.hpp"
#include "psd/algo/common/batched_rollout.hpp"
#include "psd/core/error.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/dominance/risk.hpp"

namespace psd::algo {

namespace {

float sigmoid(float x) { return 1.0f / (1.0f + std::exp(-x)); }

}  // namespace

Discriminator::Discriminator(const MatrixF& reference, std::vector<int> hidden, double learning_rate, Rng& rng)
    : net_(mlp_sizes(static_cast<int>(reference.cols()), hidden, 1), rng), adam_(net_.num_parameters(), learning_rate) {
  if (reference.rows() < 1) throw InvalidArgument("Discriminator: no reference steps");
  shift_ = reference.colwise().mean().transpose();
  scale_.resize(reference.cols());
  for (Eigen::Index c = 0; c < reference.cols(); ++c) {
    const float sd = std::sqrt((reference.col(c).array() - shift_[c]).square().mean());
    scale_[c] = sd > 1e-6f ? 1.0f / sd : 1.0f;
  }
}

MatrixF Discriminator::standardise(const MatrixF& inputs) const {
  if (inputs.cols() != shift_.size()) throw InvalidArgument("Discriminator: inputs have the wrong number of columns");
  return (inputs.rowwise() - shift_.transpose()).array().rowwise() * scale_.transpose().array();
}

VectorF Discriminator::logits(const MatrixF& inputs) const { return net_.predict(standardise(inputs)).col(0); }

VectorF Discriminator::costs(const MatrixF& inputs, GailCost form) const {
  VectorF l = logits(inputs);
  if (form == GailCost::kLogit) return l;
  for (Eigen::Index i = 0; i < l.size(); ++i) l[i] = -softplus(-l[i]);  // log sigmoid(l)
  return l;
}

double Discriminator::train_step(const MatrixF& policy_inputs, const VectorF& policy_weights, const MatrixF& expert_inputs,
                                 const VectorF& expert_weights) {
  const auto np = policy_inputs.rows(), ne = expert_inputs.rows();
  if (np < 1 || ne < 1) throw InvalidArgument("Discriminator::train_step: both classes need samples");
  if (policy_weights.size() != np || expert_weights.size() != ne) throw InvalidArgument("Discriminator::train_step: one weight per row");
  const float wp = policy_weights.sum(), we = expert_weights.sum();
  if (!(wp > 0) || !(we > 0)) throw InvalidArgument("Discriminator::train_step: weights must sum to > 0");
  MatrixF x(np + ne, shift_.size());
  x.topRows(np) = standardise(policy_inputs);
  x.bottomRows(ne) = standardise(expert_inputs);
  const Eigen::Map<MatrixF> out = net_.forward(x, ws_);
  // loss = sum_p w softplus(-l) / wp + sum_e w softplus(l) / we; dloss/dl = w (sigmoid(l) - 1) / wp and w sigmoid(l) / we
  MatrixF dl(np + ne, 1);
  double loss = 0;
  for (Eigen::Index i = 0; i < np + ne; ++i) {
    const float l = out(i, 0);
    if (i < np) {
      const float w = policy_weights[i] / wp;
      loss += w * softplus(-l);
      dl(i, 0) = w * (sigmoid(l) - 1.0f);
    } else {
      const float w = expert_weights[i - np] / we;
      loss += w * softplus(l);
      dl(i, 0) = w * sigmoid(l);
    }
  }
  VectorF grad = VectorF::Zero(net_.num_parameters());
  net_.backward(dl, ws_, grad);
  adam_.step(net_.parameters(), grad);
  return loss;
}

double empirical_cvar(std::vector<double> costs, double alpha) {
  if (costs.empty()) throw InvalidArgument("empirical_cvar: no costs");
  if (!(alpha >= 0 && alpha < 1)) throw InvalidArgument("empirical_cvar: alpha must be in [0, 1)");
  // the upper tail of the cost is the lower tail of the reward -C
  const Vector rewards = -Eigen::Map<const Vector>(costs.data(), static_cast<Eigen::Index>(costs.size()));
  const auto profile = dominance::risk_profile(rewards, Vector::Ones(rewards.size()), {1 - alpha});
  return -profile.cvar[0];
}

std::vector<double> cvar_terminal_rewards(const std::vector<double>& trajectory_costs, double alpha, double weight) {
  if (trajectory_costs.empty()) throw InvalidArgument("cvar_terminal_rewards: no costs");
  if (!(alpha >= 0 && alpha < 1) || !(weight >= 0)) throw InvalidArgument("cvar_terminal_rewards: need alpha in [0, 1) and weight >= 0");
  const Vector rewards = -Eigen::Map<const Vector>(trajectory_costs.data(), static_cast<Eigen::Index>(trajectory_costs.size()));
  const double nu = -dominance::risk_profile(rewards, Vector::Ones(rewards.size()), {1 - alpha}).var[0];
  std::vector<double> out(trajectory_costs.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = -weight / (1 - alpha) * std::max(0.0, trajectory_costs[i] - nu);
  return out;
}

void GailOptions::validate() const {
  if (iterations < 0 || rollouts < 1) throw InvalidArgument("GailOptions: need iterations >= 0 and rollouts >= 1");
  if (!(discriminator_learning_rate > 0) || discriminator_steps < 0)
    throw InvalidArgument("GailOptions: need discriminator_learning_rate > 0 and discriminator_steps >= 0");
  if (!(cvar_weight >= 0) || !(cvar_alpha >= 0 && cvar_alpha < 1))
    throw InvalidArgument("GailOptions: need cvar_weight >= 0 and cvar_alpha in [0, 1)");
  if (checkpoint_every < 0) throw InvalidArgument("GailOptions: checkpoint_every must be >= 0");
  ppo.validate();
}

// the checkpoint's log entries, keyed by the member names
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PpoStats, mean_return, approx_kl, policy_steps, clip_fraction, value_loss)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(GailIterationLog, iteration, discriminator_loss, policy_accuracy, expert_accuracy, mean_cost,
                                   cvar_cost, pareto_min, pareto_avg, ppo, mean_features, seconds)

namespace {

using Clock = std::chrono::steady_clock;

// The discriminator's rows for trajectories: (observation, action, 0) per
// step, then with absorbing states one row (reference mean, 1) per episode
// that ended before the horizon, weighted by its number of absorbing steps.
struct StepRows {
  MatrixF inputs;
  VectorF weights;
  std::vector<int> absorbing_steps;  // per trajectory
};

StepRows step_rows(const std::vector<env::Trajectory>& trajectories, int no, int na, int horizon, const VectorF* absorbing_row) {
  MatrixF obs, act;
  VectorF unused;
  stack_steps(trajectories, std::vector<double>(trajectories.size(), 1.0), no, na, obs, act, unused);
  StepRows rows;
  for (const auto& t : trajectories) rows.absorbing_steps.push_back(absorbing_row && t.terminated ? horizon - t.steps : 0);
  Eigen::Index extra = 0;
  for (int a : rows.absorbing_steps) extra += a > 0 ? 1 : 0;
  rows.inputs = MatrixF::Zero(obs.rows() + extra, no + na + 1);
  rows.inputs.topLeftCorner(obs.rows(), no) = obs;
  rows.inputs.block(0, no, obs.rows(), na) = act;
  rows.weights = VectorF::Ones(obs.rows() + extra);
  Eigen::Index r = obs.rows();
  for (int a : rows.absorbing_steps)
    if (a > 0) {
      rows.inputs.row(r) = absorbing_row->transpose();
      rows.weights[r++] = static_cast<float>(a);
    }
  return rows;
}

// gamma + gamma^2 + ... + gamma^k
double discounted_count(double gamma, int k) { return gamma == 1 ? k : gamma * (1 - std::pow(gamma, k)) / (1 - gamma); }

constexpr const char* kFormat = "psd-gail-checkpoint-2";  // 2: the PPO statistics nested under "ppo"

void write_checkpoint(const std::string& path, int next_iteration, const GaussianMlp& policy, PpoUpdater& ppo,
                      Discriminator& disc, const std::vector<GailIterationLog>& log) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["iteration"] = next_iteration;
  j["policy"] = nlohmann::json::parse(policy.to_json());
  j["value"] = nlohmann::json::parse(ppo.value().to_json());
  j["discriminator"] = nlohmann::json::parse(disc.network().to_json());
  j["policy_adam"] = checkpoint::adam_json(ppo.policy_adam());
  j["value_adam"] = checkpoint::adam_json(ppo.value_adam());
  j["discriminator_adam"] = checkpoint::adam_json(disc.adam());
  j["log"] = log;
  write_file_atomic(path, j.dump());
}

int read_checkpoint(const std::string& path, int total_iterations, GaussianMlp& policy, PpoUpdater& ppo, Discriminator& disc,
                    std::vector<GailIterationLog>& log) {
  const nlohmann::json j = checkpoint::read_file(path, kFormat);
  try {
    GaussianMlp p = GaussianMlp::from_json(j.at("policy").dump());
    Mlp v = Mlp::from_json(j.at("value").dump()), d = Mlp::from_json(j.at("discriminator").dump());
    checkpoint::check_same_shape(p, policy, "policy");
    checkpoint::check_same_shape(v, ppo.value(), "value network");
    checkpoint::check_same_shape(d, disc.network(), "discriminator");
    const int iteration = static_cast<int>(checked_integer(j.at("iteration"), "iteration", std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
    // the log's integers checked first: the type macros' get<int> casts a float unchecked
    constexpr long long kMin = std::numeric_limits<int>::min(), kMax = std::numeric_limits<int>::max();
    for (const auto& entry : j.at("log")) {
      checked_integer(entry.at("iteration"), "a log entry's iteration", kMin, kMax);
      checked_integer(entry.at("ppo").at("policy_steps"), "a log entry's policy_steps", kMin, kMax);
    }
    auto read_log = j.at("log").get<std::vector<GailIterationLog>>();
    checkpoint::check_iteration(iteration, read_log.size(), total_iterations);
    checkpoint::read_adam(j.at("policy_adam"), ppo.policy_adam());
    checkpoint::read_adam(j.at("value_adam"), ppo.value_adam());
    checkpoint::read_adam(j.at("discriminator_adam"), disc.adam());
    policy = std::move(p);
    ppo.value() = std::move(v);
    disc.network() = std::move(d);
    ppo.set_value_fitted(iteration > 0);
    log = std::move(read_log);
    return iteration;
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0, e.what());
  }
}

}  // namespace

GailResult train_gail(const env::Environment& env, const std::vector<env::Trajectory>& demos, const GaussianMlp& initial,
                      const GailOptions& options, const GailCallback& on_iteration) {
  options.validate();
  if (demos.empty()) throw InvalidArgument("train_gail: no demonstrations");
  const int no = env.observation_size(), na = env.action_size();
  if (initial.observation_size() != no || initial.action_size() != na)
    throw InvalidArgument("train_gail: the policy's sizes differ from the environment's");
  const SampleSet demo_features = env::feature_set(env, demos);
  const StepRows expert_steps = step_rows(demos, no, na, env.max_steps(), nullptr);
  // the absorbing state's input: the demonstrations' mean step with the flag set
  VectorF absorbing = expert_steps.inputs.colwise().mean().transpose();
  absorbing[no + na] = 1;
  const VectorF* absorbing_row = options.absorbing_states ? &absorbing : nullptr;
  const StepRows expert = step_rows(demos, no, na, env.max_steps(), absorbing_row);

  Rng init_rng(Rng::child(options.seed, 0xD15C).next_u64());
  GaussianMlp policy = initial;
  Discriminator disc(expert_steps.inputs, options.discriminator_hidden, options.discriminator_learning_rate, init_rng);
  PpoUpdater ppo(policy, options.ppo, init_rng);
  GailResult result{policy, disc.network(), {}};
  int first = 0;
  if (!options.resume_from.empty()) first = read_checkpoint(options.resume_from, options.iterations, policy, ppo, disc, result.log);

  std::vector<VectorF> rewards;
  const auto gamma = options.ppo.gamma;
  const auto step = [&](int it) {
    const auto t0 = Clock::now();
    GailIterationLog log;
    log.iteration = it;
    RolloutBatchOptions ro;
    ro.count = options.rollouts;
    ro.seed = Rng::child(options.seed, static_cast<std::uint64_t>(it)).next_u64();
    ro.record_positions = false;
    const std::vector<env::Trajectory> rollouts = collect_rollouts(env, policy, ro);
    const StepRows steps = step_rows(rollouts, no, na, env.max_steps(), absorbing_row);
    // discriminator
    for (int s = 0; s < options.discriminator_steps; ++s) {
      const double loss = disc.train_step(steps.inputs, steps.weights, expert.inputs, expert.weights);
      if (s == 0) log.discriminator_loss = loss;
    }
    const VectorF cost = disc.costs(steps.inputs, options.cost);
    const VectorF expert_logits = disc.logits(expert.inputs);
    const VectorF policy_logits = disc.logits(steps.inputs);
    log.policy_accuracy = steps.weights.dot((policy_logits.array() > 0).cast<float>().matrix()) / steps.weights.sum();
    log.expert_accuracy = expert.weights.dot((expert_logits.array() < 0).cast<float>().matrix()) / expert.weights.sum();
    // rewards -log D per step; an absorbing tail of k steps adds gamma (1 + ... + gamma^(k-1)) (-log D_abs)
    // to the last step. The trajectory cost C = sum_t log D, absorbing steps included.
    const float absorbing_cost = absorbing_row ? disc.costs(absorbing.transpose(), options.cost).coeff(0) : 0.0f;
    rewards.assign(rollouts.size(), VectorF());
    std::vector<double> trajectory_cost(rollouts.size());
    Eigen::Index row = 0;
    for (std::size_t i = 0; i < rollouts.size(); ++i) {
      const int n = rollouts[i].steps, k = steps.absorbing_steps[i];
      rewards[i] = -cost.segment(row, n);
      trajectory_cost[i] = cost.segment(row, n).cast<double>().sum() + k * static_cast<double>(absorbing_cost);
      if (k > 0) rewards[i][n - 1] -= static_cast<float>(discounted_count(gamma, k) * absorbing_cost);
      row += n;
    }
    log.mean_cost = Eigen::Map<const Vector>(trajectory_cost.data(), static_cast<Eigen::Index>(trajectory_cost.size())).mean();
    log.cvar_cost = empirical_cvar(trajectory_cost, options.cvar_alpha);
    if (options.cvar_weight > 0) {
      const auto extra = cvar_terminal_rewards(trajectory_cost, options.cvar_alpha, options.cvar_weight);
      for (std::size_t i = 0; i < rollouts.size(); ++i) rewards[i][rollouts[i].steps - 1] += static_cast<float>(extra[i]);
    }
    const SampleSet samples = env::feature_set(env, rollouts);
    const auto pareto = dominance::pareto_dominance(samples, demo_features, env.sense());
    log.pareto_min = pareto.min;
    log.pareto_avg = pareto.avg;
    log.mean_features = samples.features().colwise().mean().transpose();
    // policy
    log.ppo = ppo.update(policy, rollouts, rewards);
    log.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return log;
  };
  const auto save = [&](int done, const std::vector<GailIterationLog>& log) {
    write_checkpoint(options.checkpoint_path, done, policy, ppo, disc, log);
  };
  const auto report = [&](const GailIterationLog& l) {
    if (on_iteration) on_iteration(l);
    return true;
  };
  run_iterations(first, options.iterations, result.log, CheckpointCadence{options.checkpoint_every, options.checkpoint_path},
                 step, report, save);
  result.policy = policy;
  result.discriminator = disc.network();
  return result;
}

}  // namespace psd::algo
