// Algorithm 1 of the paper (policy-model PSD) with REINFORCE (Williams 1992).
#include "psd/algo/psd_policy_gradient.hpp"

#include <fmt/format.h>

#include <chrono>
#include <limits>
#include <sstream>
#include <nlohmann/json.hpp>

#include "common/checkpoint.hpp"
#include "common/model_json.hpp"
#include "common/iteration_loop.hpp"
#include "psd/core/file.hpp"
#include "psd/algo/common/batched_rollout.hpp"
#include "psd/core/error.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/dominance/subdominance.hpp"
#include "psd/ot/quadratic.hpp"
#include "psd/core/interrupt.hpp"

namespace psd::algo {

AlphaUpdate parse_alpha_update(std::string_view text) {
  if (text == "ascent") return AlphaUpdate::kAscent;
  if (text == "descent") return AlphaUpdate::kDescent;
  throw InvalidArgument("alpha_update: expected ascent or descent, got " + std::string(text));
}

void PsdTrainerOptions::validate() const {
  if (iterations < 0 || rollouts < 1) throw InvalidArgument("PsdTrainerOptions: need iterations >= 0 and rollouts >= 1");
  if (!(learning_rate > 0) || !(alpha_learning_rate > 0)) throw InvalidArgument("PsdTrainerOptions: learning rates must be > 0");
  if (!(margin >= 0) || !(lambda > 0)) throw InvalidArgument("PsdTrainerOptions: need margin >= 0 and lambda > 0");
  if (!(alpha_floor >= 0)) throw InvalidArgument("PsdTrainerOptions: alpha_floor must be >= 0");
  if (checkpoint_every < 0) throw InvalidArgument("PsdTrainerOptions: checkpoint_every must be >= 0");
}

Vector standardized_feature_scale(const SampleSet& demos) {
  const Matrix& f = demos.features();
  const auto k = f.cols();
  Vector scale(k);
  for (Eigen::Index c = 0; c < k; ++c) {
    const double mean = f.col(c).mean();
    double spread = std::sqrt((f.col(c).array() - mean).square().mean());
    if (!(spread > 0)) spread = std::max(std::abs(mean), 1.0);
    scale[c] = static_cast<double>(k) / spread;
  }
  return scale;
}

Vector step_alpha(const Vector& alpha, const Vector& gradient, AlphaUpdate update, double floor, Adam& adam) {
  if (gradient.size() != alpha.size()) throw InvalidArgument("step_alpha: gradient and alpha differ in size");
  VectorF a = alpha.cast<float>();
  const VectorF g = (update == AlphaUpdate::kAscent ? -gradient : gradient).cast<float>();
  adam.step(a, g);  // Adam descends: ascent passes the negated gradient
  return project_alpha(a.cast<double>(), floor);
}

std::vector<std::string> progress_columns(const std::vector<std::string>& names) {
  std::vector<std::string> c{"iteration",         "train/objective", "train/matched",   "train/selection_objective",
                             "train/best_objective", "train/pareto_min", "train/pareto_avg", "ot/marginal_error"};
  for (const auto& n : names) c.push_back("train/mean_" + n);
  for (const auto& n : names) c.push_back("train/alpha_" + n);
  for (const char* t : {"time/rollout", "time/matching", "time/update", "time/communication"}) c.emplace_back(t);
  return c;
}

std::vector<double> progress_values(const IterationLog& l) {
  std::vector<double> v{static_cast<double>(l.iteration), l.objective, l.matched, l.selection_objective, l.best_objective,
                        l.pareto_min, l.pareto_avg, l.marginal_error};
  v.insert(v.end(), l.mean_features.data(), l.mean_features.data() + l.mean_features.size());
  v.insert(v.end(), l.alpha.data(), l.alpha.data() + l.alpha.size());
  v.insert(v.end(), {l.rollout_seconds, l.matching_seconds, l.update_seconds, l.communication_seconds});
  return v;
}

std::string progress_csv_header(const std::vector<std::string>& names) {
  std::string s;
  const std::vector<std::string> columns = progress_columns(names);
  for (std::size_t c = 0; c < columns.size(); ++c) s += (c ? "," : "") + columns[c];
  return s + "\n";
}

std::string progress_csv_row(const IterationLog& l) {
  std::string s = fmt::format("{},{:.8g},{:.8g},{:.8g},{:.8g},{:.4f},{:.4f},{:.3g}", l.iteration, l.objective, l.matched,
                              l.selection_objective, l.best_objective, l.pareto_min, l.pareto_avg, l.marginal_error);
  for (Eigen::Index k = 0; k < l.mean_features.size(); ++k) s += fmt::format(",{:.6g}", l.mean_features[k]);
  for (Eigen::Index k = 0; k < l.alpha.size(); ++k) s += fmt::format(",{:.4f}", l.alpha[k]);
  return s + fmt::format(",{:.6f},{:.6f},{:.6f},{:.6f}\n", l.rollout_seconds, l.matching_seconds, l.update_seconds,
                         l.communication_seconds);
}

std::string progress_jsonl_row(const IterationLog& l, const std::vector<std::string>& names) {
  const std::vector<std::string> columns = progress_columns(names);
  const std::vector<double> values = progress_values(l);
  nlohmann::ordered_json j;
  j[columns[0]] = l.iteration;
  for (std::size_t c = 1; c < columns.size(); ++c) j[columns[c]] = values[c];
  return j.dump() + "\n";
}

std::string progress_csv(const std::vector<algo::IterationLog>& log, const std::vector<std::string>& names) {
  std::string s = progress_csv_header(names);
  for (const auto& l : log) s += progress_csv_row(l);
  return s;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

using checkpoint::to_std;

struct TrainerState {
  int iteration = 0;
  Vector alpha;
  Adam policy_adam, alpha_adam;
  double best_objective = INFINITY;
  int best_iteration = 0;
  VectorF best_params;
  Vector best_alpha;
  std::vector<IterationLog> log;  // every iteration so far, restored on resume
};

}  // namespace

// the checkpoint's log entries: one JSON object per iteration, keyed by the member names
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(IterationLog, iteration, objective, matched, selection_objective, best_objective, pareto_min, pareto_avg,
                                   marginal_error, mean_features, alpha, rollout_seconds, matching_seconds, update_seconds)

namespace {

void write_checkpoint(const std::string& path, const GaussianMlp& policy, const TrainerState& s) {
  nlohmann::json j;
  j["format"] = "psd-trainer-checkpoint-3";
  j["iteration"] = s.iteration;
  j["policy"] = nlohmann::json::parse(policy.to_json());
  j["alpha"] = to_std(s.alpha);
  j["adam"] = checkpoint::adam_json(s.policy_adam);
  j["alpha_adam"] = checkpoint::adam_json(s.alpha_adam);
  j["best_objective"] = s.best_objective;
  j["best_iteration"] = s.best_iteration;
  j["best_params"] = to_std(s.best_params);
  j["best_alpha"] = to_std(s.best_alpha);
  j["log"] = s.log;
  write_file_atomic(path, j.dump());
}

void read_checkpoint(const std::string& path, int total_iterations, GaussianMlp& policy, TrainerState& s) {
  const nlohmann::json j = checkpoint::read_file(path, "psd-trainer-checkpoint-3");
  try {
    GaussianMlp loaded = GaussianMlp::from_json(j.at("policy").dump());
    checkpoint::check_same_shape(loaded, policy, "policy");
    const auto k = s.alpha.size();
    Vector alpha = checkpoint::vector_d(j.at("alpha")), best_alpha = checkpoint::vector_d(j.at("best_alpha"));
    VectorF best_params = checkpoint::vector_f(j.at("best_params"));
    if (alpha.size() != k || best_alpha.size() != k) throw InvalidArgument("the checkpoint's alpha has another number of features");
    if (best_params.size() != policy.parameters().size()) throw InvalidArgument("the checkpoint's best policy has another shape");
    const int iteration = static_cast<int>(checked_integer(j.at("iteration"), "iteration", std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
    // the log's integers checked first: the type macro's get<int> casts a float unchecked
    for (const auto& entry : j.at("log"))
      checked_integer(entry.at("iteration"), "a log entry's iteration", std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    auto log = j.at("log").get<std::vector<IterationLog>>();
    checkpoint::check_iteration(iteration, log.size(), total_iterations);
    for (const IterationLog& l : log)
      if (l.alpha.size() != k || l.mean_features.size() != k) throw InvalidArgument("a log entry has another number of features");
    checkpoint::read_adam(j.at("adam"), s.policy_adam);
    checkpoint::read_adam(j.at("alpha_adam"), s.alpha_adam);
    policy = std::move(loaded);
    s.iteration = iteration;
    s.alpha = std::move(alpha);
    s.best_objective = j.at("best_objective");
    s.best_iteration = j.at("best_iteration");
    s.best_params = std::move(best_params);
    s.best_alpha = std::move(best_alpha);
    s.log = std::move(log);
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0, e.what());
  }
}

}  // namespace

PsdTrainResult train_psd(const env::Environment& env, const SampleSet& demos, const GaussianMlp& initial,
                         const PsdTrainerOptions& options, const IterationCallback& on_iteration,
                         const RolloutFunction& rollouts_of) {
  if (rollouts_of) return train_psd(env::spaces_of(env), demos, initial, options, on_iteration, rollouts_of);
  return train_psd(env::spaces_of(env), demos, initial, options, on_iteration,
                   [&env](const GaussianMlp& p, const RolloutBatchOptions& ro) { return collect_rollouts(env, p, ro); });
}

PsdTrainResult train_psd(const env::Spaces& spaces, const SampleSet& demos, const GaussianMlp& initial,
                         const PsdTrainerOptions& options, const IterationCallback& on_iteration,
                         const RolloutFunction& rollouts_of) {
  options.validate();
  spaces.validate();
  if (!rollouts_of) throw InvalidArgument("train_psd: an environment given by its spaces needs the rollout function");
  if (initial.observation_size() != spaces.observation_size || initial.action_size() != spaces.action_size)
    throw InvalidArgument(fmt::format("train_psd: the policy maps {} observations to {} actions; the environment has {} and {}",
                                      initial.observation_size(), initial.action_size(), spaces.observation_size,
                                      spaces.action_size));
  const auto k = static_cast<int>(spaces.feature_names.size());
  if (demos.num_features() != k) throw InvalidArgument("train_psd: the demonstrations have another number of features");
  const Vector scale = options.feature_scale.size() ? options.feature_scale : Vector::Ones(k);
  if (scale.size() != k || (scale.array() <= 0).any()) throw InvalidArgument("train_psd: feature_scale needs K entries > 0");
  if (options.alpha_floor * k > 1) throw InvalidArgument("train_psd: alpha_floor * K exceeds 1");

  GaussianMlp policy = initial;
  const Vector reference_alpha = Vector::Constant(k, 1.0 / k);  // alpha's start and the model-selection weighting
  TrainerState st{0, reference_alpha, Adam(policy.num_parameters(), options.learning_rate),
                  Adam(k, options.alpha_learning_rate), INFINITY, 0, policy.parameters(), Vector::Constant(k, 1.0 / k), {}};
  if (!options.resume_from.empty()) read_checkpoint(options.resume_from, options.iterations, policy, st);

  PsdTrainResult result{policy, policy, st.best_alpha, st.best_iteration, st.best_objective, {}};
  const int no = spaces.observation_size, na = spaces.action_size;
  const distributed::Communicator& comm = options.communicator;
  const int n = options.rollouts;
  // this rank's rollouts [first, last) of each iteration
  const auto first = static_cast<int>(distributed::share_begin(static_cast<std::size_t>(n), comm.rank(), comm.size()));
  const auto last = static_cast<int>(distributed::share_begin(static_cast<std::size_t>(n), comm.rank() + 1, comm.size()));
  const auto params = static_cast<Eigen::Index>(policy.num_parameters());
  MatrixF obs, act, per_rollout(n, params);  // per_rollout: row i is rollout i's gradient
  VectorF weights, grad(params);
  Matrix features(n, k);
  MlpWorkspace workspace;
  // the demonstrations under the environment's feature names (the subdominance needs equal names)
  const SampleSet demo_set(demos.features(), demos.weights(), spaces.feature_names);
  const auto step = [&](int it) {
    check_interrupt();  // Ctrl-C from Python; the checkpoints written so far stay (psd/core/interrupt.hpp)
    st.iteration = it;
    IterationLog log;
    log.iteration = it;
    // 1. rollouts: this rank's share, each with its own child streams; the
    // features gathered by a sum in which every entry has one non-zero term
    auto t0 = Clock::now();
    RolloutBatchOptions ro;
    ro.seed = Rng::child(options.seed, static_cast<std::uint64_t>(st.iteration)).next_u64();
    ro.record_positions = false;
    for (int i = first; i < last; ++i) ro.episodes.push_back(static_cast<std::uint64_t>(i));
    const std::vector<env::Trajectory> rollouts =
        ro.episodes.empty() ? std::vector<env::Trajectory>{} : rollouts_of(policy, ro);
    if (rollouts.size() != ro.episodes.size())
      throw InvalidArgument(fmt::format("train_psd: the rollout function returned {} episodes for {}", rollouts.size(),
                                        ro.episodes.size()));
    for (const env::Trajectory& t : rollouts)
      if (t.features.size() != k || t.steps < 1 || t.observations.size() != static_cast<std::size_t>(t.steps * no) ||
          t.actions.size() != static_cast<std::size_t>(t.steps * na))
        throw InvalidArgument("train_psd: a rollout needs at least one step, observation_size and action_size floats per "
                              "step and one value per feature");
    features.setZero();
    for (int i = first; i < last; ++i) features.row(i) = rollouts[static_cast<std::size_t>(i - first)].features.transpose();
    // the collectives' time (none with one process)
    const auto collective = [&](const auto& call) {
      if (comm.size() == 1) return;
      const auto tc = Clock::now();
      call();
      log.communication_seconds += since(tc);
    };
    collective([&] { comm.allreduce_sum(features.data(), static_cast<std::size_t>(features.size())); });
    const SampleSet samples = env::feature_set(spaces.feature_names, features);
    log.rollout_seconds = since(t0);
    // 2. on the root: matching with the subdominance cost (eq. 8), quadratically
    // regularised, the signals, model selection and the alpha step; the signals
    // and alpha go to every rank
    t0 = Clock::now();
    std::vector<double> shared(static_cast<std::size_t>(n + k));  // signals, then alpha
    if (comm.is_root()) {
      PsdStepOptions po;
      po.alpha = st.alpha.cwiseProduct(scale);
      po.margin = options.margin;
      po.lambda = options.lambda;
      po.signal = options.signal;
      const PsdStep matched = psd_step(samples, demo_set, po);
      const dominance::MatchResult& match = matched.match;
      log.objective = match.objective;
      log.matched = match.value;
      log.marginal_error = match.marginal_error;
      // model selection at this iteration's alpha (C.2), or at the reference alpha, so that objectives of
      // different iterations compare under one weighting
      log.selection_objective = log.objective;
      if (options.learn_alpha && options.signal != PsdSignal::kAverageSubdominance &&
          options.selection == ModelSelection::kReferenceAlpha) {
        dominance::MatchOptions reference;
        reference.solver = dominance::MatchSolver::kQuadratic;
        reference.reg = options.lambda;
        reference.alpha = reference_alpha.cwiseProduct(scale);
        reference.margin = options.margin;
        log.selection_objective = dominance::match(samples, demo_set, reference).objective;
      }
      const auto pareto = dominance::pareto_dominance(samples, demo_set, Sense::kCost);
      log.pareto_min = pareto.min;
      log.pareto_avg = pareto.avg;
      log.mean_features = samples.features().colwise().mean().transpose();
      log.alpha = st.alpha;
      if (log.selection_objective < st.best_objective) {
        st.best_objective = log.selection_objective;
        st.best_iteration = st.iteration;
        st.best_params = policy.parameters();
        st.best_alpha = st.alpha;
      }
      log.best_objective = st.best_objective;
      if (options.learn_alpha) {
        const Vector g =
            dominance::subdominance_gradient(samples, demo_set, match.plan, st.alpha, options.margin, Sense::kCost, scale).alpha;
        st.alpha = step_alpha(st.alpha, g, options.alpha_update, options.alpha_floor, st.alpha_adam);
      }
      std::copy(matched.signal.data(), matched.signal.data() + n, shared.begin());
      std::copy(st.alpha.data(), st.alpha.data() + k, shared.begin() + n);
    }
    collective([&] { comm.broadcast(shared); });
    st.alpha = Eigen::Map<const Vector>(shared.data() + n, k);
    log.matching_seconds = since(t0);
    // 3. REINFORCE on sum_i a_i sum_t log pi(a_t | s_t): rollout i's gradient on
    // its own rows, gathered, then summed in rollout order (the same additions
    // whatever the rank count)
    t0 = Clock::now();
    per_rollout.setZero();
    for (int i = first; i < last; ++i) {
      const env::Trajectory& t = rollouts[static_cast<std::size_t>(i - first)];
      obs = Eigen::Map<const MatrixF>(t.observations.data(), t.steps, no);
      act = Eigen::Map<const MatrixF>(t.actions.data(), t.steps, na);
      weights.setConstant(t.steps, static_cast<float>(shared[static_cast<std::size_t>(i)]));
      grad.setZero();
      policy.weighted_log_prob(obs, act, weights, &grad, &workspace);
      per_rollout.row(i) = grad.transpose();
    }
    collective([&] { comm.allreduce_sum(per_rollout.data(), static_cast<std::size_t>(per_rollout.size())); });
    grad.setZero();
    for (int i = 0; i < n; ++i) grad += per_rollout.row(i).transpose();
    st.policy_adam.step(policy.parameters(), grad);
    log.update_seconds = since(t0);
    return log;
  };
  const auto save = [&](int done, const std::vector<IterationLog>&) {
    if (!comm.is_root()) return;  // the root's state is the run's
    TrainerState saved = st;
    saved.iteration = done;  // the next iteration to run
    write_checkpoint(options.checkpoint_path, policy, saved);
  };
  // the root reports each iteration; its answer (go on or stop) reaches every rank
  const auto report = [&](const IterationLog& l) {
    bool go_on = true;
    if (comm.is_root() && on_iteration) go_on = on_iteration(l, policy) != IterationControl::kStop;
    if (comm.size() > 1) {
      std::vector<double> flag{go_on ? 1.0 : 0.0};
      comm.broadcast(flag);
      go_on = flag[0] != 0;
    }
    return go_on;
  };
  run_iterations(st.iteration, options.iterations, st.log, CheckpointCadence{options.checkpoint_every, options.checkpoint_path},
                 step, report, save);
  result.log = std::move(st.log);
  result.final_policy = policy;
  result.best_policy = policy;
  result.best_policy.parameters() = st.best_params;
  result.best_alpha = st.best_alpha;
  result.best_iteration = st.best_iteration;
  result.best_objective = st.best_objective;
  return result;
}

}  // namespace psd::algo
