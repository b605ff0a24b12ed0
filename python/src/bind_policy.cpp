// Policies, the built-in environments, rollouts, demonstration files and
// Algorithm 1 training: the C++ objects behind psd.GaussianMlpPolicy,
// psd.envs, psd.read_steps_csv / write_steps_csv and psd.train.
#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <exception>
#include <filesystem>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "convert.hpp"
#include "psd/algo/behavior_cloning.hpp"
#include "psd/algo/common/batched_rollout.hpp"
#include "psd/algo/options_json.hpp"
#include "psd/algo/common/gaussian_mlp.hpp"
#include "psd/algo/common/psd_signal.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/core/rng.hpp"
#include "psd/experiments/demonstrations.hpp"
#include "psd/experiments/registry.hpp"
#include "psd/experiments/run_config.hpp"
#include "psd/experiments/train.hpp"

namespace py = pybind11;

namespace psd::python {

namespace {

using algo::MatrixF;
using algo::VectorF;

// A policy with its own stream for act(seed=None).
struct Policy {
  algo::GaussianMlp net;
  Rng rng{0};
};

// observations as a B x n float32 matrix (a 1-D array is one row)
MatrixF rows_of(const py::handle& object, int n, const char* argument, bool* was_vector = nullptr) {
  Matrix m;
  const py::array array = py::array::ensure(object);
  if (array && array.ndim() == 1) {
    const Vector v = to_vector(object, argument);
    m = v.transpose();
    if (was_vector) *was_vector = true;
  } else {
    m = to_matrix(object, argument);
    if (was_vector) *was_vector = false;
  }
  if (m.cols() != n) throw InvalidArgument(fmt::format("{}: expected {} columns, got {}", argument, n, m.cols()));
  return m.cast<float>();
}

py::array_t<float> float_array(const MatrixF& m, bool as_vector) {
  if (as_vector) return py::array_t<float>(m.cols(), m.data());
  py::array_t<float> out({m.rows(), m.cols()});
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) out.mutable_at(i, j) = m(i, j);
  return out;
}

py::array_t<float> steps_array(const std::vector<float>& values, int steps, int width) {
  py::array_t<float> out({steps, width});
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

// A built-in environment and one episode's state: what psd.envs wraps.
struct EnvCore {
  std::shared_ptr<const env::Environment> env;
  std::unique_ptr<env::EnvState> state;
  std::vector<float> observation;
  Vector episode_features;
  bool done = true;

  explicit EnvCore(std::shared_ptr<const env::Environment> e) : env(std::move(e)) {}

  py::array_t<float> reset(std::uint64_t seed) {
    state = env->new_state();
    observation.assign(static_cast<std::size_t>(env->observation_size()), 0.0f);
    env->reset(*state, seed, observation.data());
    episode_features = Vector::Zero(static_cast<Eigen::Index>(env->feature_names().size()));
    done = false;
    return py::array_t<float>(static_cast<py::ssize_t>(observation.size()), observation.data());
  }

  py::tuple step(const py::handle& action_object) {
    if (!state) throw InvalidArgument("step: call reset() first");
    if (done) throw InvalidArgument("step: the episode has ended; call reset()");
    const Vector a = to_vector(action_object, "action");
    if (a.size() != env->action_size())
      throw InvalidArgument(fmt::format("action: expected {} values, got {}", env->action_size(), a.size()));
    const VectorF action = a.cast<float>();
    // the environment adds into the episode's features in place, as in a C++ rollout (the same
    // rounding); the step's part is the difference
    const Vector before = episode_features;
    const env::StepOutcome outcome = env->step(*state, action.data(), observation.data(), episode_features.data());
    const Vector step_features = episode_features - before;
    done = outcome.terminated || outcome.truncated;
    return py::make_tuple(py::array_t<float>(static_cast<py::ssize_t>(observation.size()), observation.data()),
                          outcome.terminated, outcome.truncated, step_features);
  }
};

// n copies of an environment stepped together in one call (psd.envs.VectorEnv):
// each slot resets itself when its episode ends (SB3's VecEnv convention).
// Slot i's k-th episode is episode k n + i of a rollout batch seeded `seed`
// (its reset seed Rng::child(seed, 2 (k n + i)), as collect_rollouts and
// psd._episode_seed have it).
struct VecEnvCore {
  std::shared_ptr<const env::Environment> env;
  std::vector<std::unique_ptr<env::EnvState>> states;
  std::uint64_t seed = 0;
  std::vector<std::uint64_t> episodes;
  MatrixF observations;
  Matrix episode_features;

  VecEnvCore(std::shared_ptr<const env::Environment> e, int n) : env(std::move(e)) {
    if (n < 1) throw InvalidArgument("make_vec: n must be >= 1, got " + std::to_string(n));
    states.resize(static_cast<std::size_t>(n));
    episodes.assign(static_cast<std::size_t>(n), 0);
    observations = MatrixF::Zero(n, env->observation_size());
    episode_features = Matrix::Zero(n, static_cast<Eigen::Index>(env->feature_names().size()));
  }
  int size() const { return static_cast<int>(states.size()); }

  void reset_slot(std::size_t i) {
    states[i] = env->new_state();
    const std::uint64_t episode = episodes[i] * states.size() + i;
    env->reset(*states[i], Rng::child(seed, 2 * episode).next_u64(), observations.row(static_cast<Eigen::Index>(i)).data());
    episode_features.row(static_cast<Eigen::Index>(i)).setZero();
  }

  MatrixF reset(std::uint64_t batch_seed) {
    seed = batch_seed;
    std::fill(episodes.begin(), episodes.end(), 0);
    for (std::size_t i = 0; i < states.size(); ++i) reset_slot(i);
    return observations;
  }

  py::tuple step(const MatrixF& actions) {
    if (!states.front()) throw InvalidArgument("step: call reset() first");
    if (actions.rows() != size() || actions.cols() != env->action_size())
      throw InvalidArgument(fmt::format("actions: expected {} x {}, got {} x {}", size(), env->action_size(), actions.rows(),
                                        actions.cols()));
    if (!actions.allFinite()) throw InvalidArgument("actions: not all finite");
    const auto n = static_cast<Eigen::Index>(size());
    Matrix step_features(n, episode_features.cols()), final_features = Matrix::Zero(n, episode_features.cols());
    MatrixF final_observations = MatrixF::Zero(n, env->observation_size());
    std::vector<bool> terminated(static_cast<std::size_t>(n)), truncated(static_cast<std::size_t>(n));
    {
      ReleasedGil release;
      for (Eigen::Index i = 0; i < n; ++i) {
        const auto slot = static_cast<std::size_t>(i);
        const Vector before = episode_features.row(i).transpose();
        Vector f = before;
        const env::StepOutcome o = env->step(*states[slot], actions.row(i).data(), observations.row(i).data(), f.data());
        episode_features.row(i) = f.transpose();
        step_features.row(i) = (f - before).transpose();
        terminated[slot] = o.terminated;
        truncated[slot] = o.truncated;
        if (o.terminated || o.truncated) {  // the finished episode's last observation and features, then a new episode
          final_observations.row(i) = observations.row(i);
          final_features.row(i) = f.transpose();
          ++episodes[slot];
          reset_slot(slot);
        }
      }
    }
    return py::make_tuple(observations, py::cast(terminated), py::cast(truncated), step_features, final_observations,
                          final_features);
  }
};

// A registered environment (experiments/registry.hpp) with keyword options:
// bools, whole numbers, numbers and strings, as a JSON object.
std::shared_ptr<const env::Environment> make_env(const std::string& name, const py::kwargs& spec) {
  nlohmann::json options = nlohmann::json::object();
  for (const auto& [key, value] : spec) {
    const std::string k = py::str(key);
    if (py::isinstance<py::bool_>(value)) options[k] = value.cast<bool>();
    else if (py::isinstance<py::int_>(value)) options[k] = value.cast<long long>();
    else if (py::isinstance<py::float_>(value)) options[k] = value.cast<double>();
    else if (py::isinstance<py::str>(value)) options[k] = value.cast<std::string>();
    else throw InvalidArgument(name + ": option " + k + " must be a bool, a number or a string, got " +
                               std::string(py::str(py::type::of(value).attr("__name__"))));
  }
  return experiments::make_environment(name, options);
}

experiments::Demonstrations demonstrations_at(const env::Environment& env, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.extension() != ".csv") throw InvalidArgument("demos " + path + ": expected <stem>.csv beside its <stem>_steps.csv");
  return experiments::read_demonstrations(env, p.parent_path().string(), p.stem().string());
}

py::dict log_row(const algo::IterationLog& l, const std::vector<std::string>& columns) {
  const std::vector<double> values = algo::progress_values(l);
  py::dict row;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c == 0) row[py::str(columns[c])] = l.iteration;
    else row[py::str(columns[c])] = values[c];
  }
  return row;
}


// What psd.train passes: the options of psd train, by the CLI's names.
// psd.TrainConfig's options (config.json's "options" object, as text) read
// by the library, as psd train --config reads them; ValueError naming the key.
experiments::TrainRunOptions train_run_options(const std::string& json_text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InvalidArgument(std::string("train options: not JSON: ") + e.what());
  }
  return experiments::options_from_json(j, experiments::TrainRunOptions{});
}

// What psd.train hands the library: the run's options (psd.TrainConfig as
// JSON) and where it checkpoints.
struct TrainArgs {
  experiments::TrainRunOptions run;
  std::optional<std::string> checkpoint;
  bool resume = false;
};

experiments::TrainOptions train_options(const TrainArgs& a) {
  experiments::TrainOptions o = a.run.train;
  if (a.resume && !a.checkpoint) throw InvalidArgument("resume=True needs checkpoint=PATH");
  o.checkpoint_at(a.checkpoint.value_or(""), a.resume);
  o.validate();  // every option before the demonstrations are read or anything trains
  return o;
}

// experiments::train_on_demonstrations with the GIL released, a Python
// callback (its exception comes back once training has stopped) and the
// result as a dict for psd.TrainResult.
py::dict train_from_python(const env::Spaces& spaces, const experiments::Demonstrations& d,
                           const std::optional<Policy>& policy, const experiments::TrainOptions& o,
                           const py::object& callback, const algo::RolloutFunction& rollouts_of) {
  std::optional<algo::GaussianMlp> init;
  if (policy) init = policy->net;
  const std::vector<std::string> columns = algo::progress_columns(spaces.feature_names);
  std::exception_ptr callback_error;
  std::optional<algo::PsdTrainResult> trained;
  {
    ReleasedGil release;
    trained = experiments::train_on_demonstrations(
        spaces, d, init, o,
        [&](const algo::IterationLog& l, const algo::GaussianMlp& current) {
          if (callback.is_none()) return algo::IterationControl::kContinue;
          py::gil_scoped_acquire acquire;
          try {
            // psd.train hands in a callback of three arguments (it wraps one of two)
            const py::object answer = callback(l.iteration, log_row(l, columns), Policy{current, Rng(0)});
            // None or True: go on; False: stop; anything else is a mistake, not a stop
            if (!answer.is_none() && !py::isinstance<py::bool_>(answer))
              throw py::type_error("psd.train: the callback must return None, True or False (False stops the run); it returned " +
                                   std::string(py::str(py::repr(answer))));
            const bool stop = !answer.is_none() && !answer.cast<bool>();
            return stop ? algo::IterationControl::kStop : algo::IterationControl::kContinue;
          } catch (...) {
            callback_error = std::current_exception();
            return algo::IterationControl::kStop;
          }
        },
        rollouts_of);
  }
  if (callback_error) std::rethrow_exception(callback_error);
  const algo::PsdTrainResult& r = *trained;
  py::list log;
  for (const algo::IterationLog& l : r.log) log.append(log_row(l, columns));
  py::dict out;
  out["policy"] = Policy{r.best_policy, Rng(0)};
  out["final_policy"] = Policy{r.final_policy, Rng(0)};
  out["best_iteration"] = r.best_iteration;
  out["best_objective"] = r.best_objective;
  out["best_alpha"] = r.best_alpha;
  out["log"] = log;
  return out;
}

}  // namespace

void bind_policy(py::module_& m) {
  py::class_<env::Trajectory>(m, "Trajectory", py::dynamic_attr(), R"doc(One episode of a built-in environment.

observations (T x obs) float32: the observation each action saw (no final
observation); actions (T x act) float32, as the policy produced them (the
environment clips them); features (K,): the paper's f(xi) under the
environment's feature names; terminated: reached the goal; positions
((T + 1) x 2, or empty). Rollouts also set .seed (the episode's reset seed)
and demonstrations read from files .label.)doc")
      .def(py::init([](const py::object& observations, const py::object& actions, const Vector& features, bool terminated) {
             const Matrix o = to_matrix(observations, "observations"), a = to_matrix(actions, "actions");
             if (o.rows() != a.rows())
               throw InvalidArgument(fmt::format("Trajectory: {} observations for {} actions (the observation each action saw)",
                                                 o.rows(), a.rows()));
             if (o.rows() < 1) throw InvalidArgument("Trajectory: needs at least one step");
             env::Trajectory t;
             t.steps = static_cast<int>(o.rows());
             const MatrixF of = o.cast<float>(), af = a.cast<float>();
             t.observations.assign(of.data(), of.data() + of.size());
             t.actions.assign(af.data(), af.data() + af.size());
             t.features = features;
             t.terminated = terminated;
             return t;
           }),
           py::arg("observations"), py::arg("actions"), py::arg("features"), py::arg("terminated") = false)
      .def_property_readonly("steps", [](const env::Trajectory& t) { return t.steps; })
      .def_property_readonly("observations",
                             [](const env::Trajectory& t) {
                               const int w = t.steps ? static_cast<int>(t.observations.size()) / t.steps : 0;
                               return steps_array(t.observations, t.steps, w);
                             })
      .def_property_readonly("actions",
                             [](const env::Trajectory& t) {
                               const int w = t.steps ? static_cast<int>(t.actions.size()) / t.steps : 0;
                               return steps_array(t.actions, t.steps, w);
                             })
      .def_property_readonly("features", [](const env::Trajectory& t) { return t.features; })
      .def_property_readonly("terminated", [](const env::Trajectory& t) { return t.terminated; })
      .def_property_readonly("positions",
                             [](const env::Trajectory& t) {
                               py::array_t<double> out({static_cast<py::ssize_t>(t.positions.size() / 2), py::ssize_t{2}});
                               std::copy(t.positions.begin(), t.positions.end(), out.mutable_data());
                               return out;
                             })
      .def("__len__", [](const env::Trajectory& t) { return t.steps; });

  py::class_<Policy>(m, "GaussianMlpPolicy", R"doc(The Gaussian MLP policy of psd train and psd reproduce.

tanh hidden layers, a linear mean head and a log standard deviation per
action: one parameter each (policy_std="global") or a second head of the
network (policy_std="state"; clamped to [-20, 2]) (float32). Files are the CLI's psd-gaussian-mlp-1 JSON:
GaussianMlpPolicy.load(path) reads what `psd train --out` writes, and
save(path) writes what `psd rollout --policy` reads.)doc")
      .def(py::init([](int observation_size, int action_size, std::vector<int> hidden, std::uint64_t seed, float initial_std,
                       const std::string& policy_std) {
             if (observation_size < 1 || action_size < 1)
               throw InvalidArgument("GaussianMlpPolicy: observation_size and action_size must be >= 1");
             for (int h : hidden)
               if (h < 1) throw InvalidArgument("GaussianMlpPolicy: hidden sizes must be >= 1");
             if (!(initial_std > 0)) throw InvalidArgument("GaussianMlpPolicy: initial_std must be > 0");
             Rng rng(seed);
             const algo::PolicyStd kind = algo::parse_policy_std(policy_std);
             return Policy{algo::GaussianMlp(observation_size, action_size, std::move(hidden), rng, initial_std, kind), Rng(seed)};
           }),
           py::arg("observation_size"), py::arg("action_size"), py::arg("hidden") = std::vector<int>{64, 64, 64, 64},
           py::arg("seed") = 0, py::arg("initial_std") = 0.5f, py::arg("policy_std") = "global",
           "A freshly initialised policy (PyTorch's nn.Linear initialisation, log std = log(initial_std); with "
           "policy_std=\"state\" that is the log-std head's bias).")
      .def_static(
          "load",
          [](const py::object& path_object) {
            const std::string path = path_string(path_object);
            const std::string text = read_file(path);
            try {
              return Policy{algo::GaussianMlp::from_json(text), Rng(0)};
            } catch (const InvalidArgument& e) {
              throw InputError(path, 0, 0, e.what());
            }
          },
          py::arg("path"), "Reads a psd-gaussian-mlp-1 JSON file (psd.InputError naming it when malformed).")
      .def(
          "save",
          [](const Policy& p, const py::object& path) {
            // JSON has no NaN: it would be written as null, which load() refuses
            if (!p.net.parameters().allFinite())
              throw InvalidArgument("save: the policy's parameters are not all finite (NaN or inf); nothing was written");
            write_file_atomic(path_string(path), p.net.to_json());
          },
          py::arg("path"), "Writes the policy as psd-gaussian-mlp-1 JSON (whole or not at all; ValueError for non-finite parameters).")
      .def_static(
          "from_json", [](const std::string& text) { return Policy{algo::GaussianMlp::from_json(text), Rng(0)}; },
          py::arg("text"))
      .def("to_json", [](const Policy& p) { return p.net.to_json(); })
      .def_property_readonly("observation_size", [](const Policy& p) { return p.net.observation_size(); })
      .def_property_readonly("action_size", [](const Policy& p) { return p.net.action_size(); })
      .def_property_readonly("layer_sizes", [](const Policy& p) { return p.net.layer_sizes(); })
      .def_property_readonly("policy_std", [](const Policy& p) { return algo::to_string(p.net.policy_std()); })
      .def_property_readonly(
          "log_std", [](const Policy& p) { return VectorF(p.net.log_std()); },
          "The log standard deviations (ValueError for policy_std \"state\": see log_stds).")
      .def(
          "log_stds",
          [](const Policy& p, const py::object& obs) {
            bool vector = false;
            const MatrixF o = rows_of(obs, p.net.observation_size(), "observations", &vector);
            return float_array(p.net.log_stds(o), vector);
          },
          py::arg("observations"), "Log standard deviations for a batch of observations (B x obs -> B x act).")
      .def_property(
          "parameters", [](const Policy& p) { return p.net.parameters(); },
          [](Policy& p, const VectorF& values) {
            if (values.size() != p.net.parameters().size())
              throw InvalidArgument(fmt::format("parameters: expected {} values, got {}", p.net.parameters().size(), values.size()));
            p.net.parameters() = values;
          },
          "All parameters, flat (float32): per layer W (row-major, out x in) then b; log std last (policy_std "
          "\"global\").")
      .def(
          "mean",
          [](const Policy& p, const py::object& obs) {
            bool vector = false;
            const MatrixF o = rows_of(obs, p.net.observation_size(), "observations", &vector);
            return float_array(p.net.mean(o), vector);
          },
          py::arg("observations"), "Mean actions for a batch of observations (B x obs -> B x act; one row -> one action).")
      .def(
          "act",
          [](Policy& p, const py::object& obs, bool deterministic, const std::optional<std::uint64_t>& seed) {
            bool vector = false;
            const MatrixF o = rows_of(obs, p.net.observation_size(), "observations", &vector);
            MatrixF a = p.net.mean(o);
            if (!deterministic) {
              Rng local(seed.value_or(0));
              Rng& rng = seed ? local : p.rng;
              const MatrixF ls = p.net.log_stds(o);
              for (Eigen::Index i = 0; i < a.rows(); ++i)
                for (Eigen::Index k = 0; k < a.cols(); ++k) a(i, k) += std::exp(ls(i, k)) * static_cast<float>(rng.normal());
            }
            return float_array(a, vector);
          },
          py::arg("observations"), py::arg("deterministic") = false, py::arg("seed") = py::none(),
          "Actions: the mean plus exp(log_std) * N(0, 1) noise (seed: that stream; None: the policy's own stream, "
          "seeded 0 at load).")
      .def(
          "log_prob",
          [](const Policy& p, const py::object& obs, const py::object& actions) {
            const MatrixF o = rows_of(obs, p.net.observation_size(), "observations");
            const MatrixF a = rows_of(actions, p.net.action_size(), "actions");
            if (o.rows() != a.rows())
              throw InvalidArgument(fmt::format("log_prob: {} observations for {} actions", o.rows(), a.rows()));
            VectorF out;
            p.net.log_probs(o, a, out);
            return Vector(out.cast<double>());
          },
          py::arg("observations"), py::arg("actions"), "log pi(action | observation) per row.");

  py::class_<VecEnvCore>(m, "_VecEnvCore")
      .def(py::init([](const std::string& name, int n, const py::kwargs& spec) { return VecEnvCore(make_env(name, spec), n); }),
           py::arg("name"), py::arg("n"))
      .def_property_readonly("num_envs", &VecEnvCore::size)
      .def_property_readonly("observation_size", [](const VecEnvCore& v) { return v.env->observation_size(); })
      .def_property_readonly("action_size", [](const VecEnvCore& v) { return v.env->action_size(); })
      .def_property_readonly("max_steps", [](const VecEnvCore& v) { return v.env->max_steps(); })
      .def_property_readonly("feature_names", [](const VecEnvCore& v) { return v.env->feature_names(); })
      .def("reset", &VecEnvCore::reset, py::arg("seed"))
      .def("step", &VecEnvCore::step, py::arg("actions"));
  py::class_<EnvCore>(m, "_EnvCore")
      .def(py::init([](const std::string& name, const py::kwargs& spec) { return EnvCore(make_env(name, spec)); }),
           py::arg("name"))
      .def_property_readonly("name", [](const EnvCore& e) { return e.env->name(); })
      .def_property_readonly("observation_size", [](const EnvCore& e) { return e.env->observation_size(); })
      .def_property_readonly("action_size", [](const EnvCore& e) { return e.env->action_size(); })
      .def_property_readonly("max_steps", [](const EnvCore& e) { return e.env->max_steps(); })
      .def_property_readonly("feature_names", [](const EnvCore& e) { return e.env->feature_names(); })
      .def_property_readonly("episode_features", [](const EnvCore& e) { return e.episode_features; })
      .def("reset", &EnvCore::reset, py::arg("seed"))
      .def("step", &EnvCore::step, py::arg("action"))
      .def(
          "rollout",
          [](const EnvCore& e, const Policy& policy, int n, std::uint64_t seed, bool deterministic) {
            if (n < 1) throw InvalidArgument("rollout: n must be >= 1");
            if (policy.net.observation_size() != e.env->observation_size() || policy.net.action_size() != e.env->action_size())
              throw InvalidArgument("rollout: the policy does not fit " + e.env->name());
            algo::RolloutBatchOptions o;
            o.count = n;
            o.seed = seed;
            o.deterministic = deterministic;
            std::vector<env::Trajectory> t;
            {
              ReleasedGil release;
              t = algo::collect_rollouts(*e.env, policy.net, o);
            }
            py::list out;
            for (std::size_t i = 0; i < t.size(); ++i) {
              py::object traj = py::cast(std::move(t[i]));
              // the episode's reset seed, as collect_rollouts derives it
              traj.attr("seed") = Rng::child(seed, 2 * static_cast<std::uint64_t>(i)).next_u64();
              out.append(traj);
            }
            return out;
          },
          py::arg("policy"), py::arg("n"), py::arg("seed"), py::arg("deterministic") = false)
      .def(
          "read_steps_csv",
          [](const EnvCore& e, const py::object& path) {
            const experiments::Demonstrations d = demonstrations_at(*e.env, path_string(path));
            py::list out;
            for (std::size_t i = 0; i < d.trajectories.size(); ++i) {
              py::object traj = py::cast(d.trajectories[i]);
              traj.attr("label") = i < d.labels.size() ? py::cast(d.labels[i]) : py::none();
              traj.attr("id") = i < d.ids.size() ? py::cast(d.ids[i]) : py::none();
              out.append(traj);
            }
            return out;
          },
          py::arg("path"))
      .def(
          "write_steps_csv",
          [](const EnvCore& e, const std::vector<env::Trajectory>& trajectories, const std::vector<std::string>& labels,
             const py::object& path_object) {
            const std::string path = path_string(path_object);
            const std::filesystem::path p(path);
            if (p.extension() != ".csv") throw InvalidArgument("write_steps_csv " + path + ": expected <stem>.csv");
            if (!labels.empty() && labels.size() != trajectories.size())
              throw InvalidArgument(fmt::format("write_steps_csv: {} labels for {} trajectories", labels.size(), trajectories.size()));
            experiments::Demonstrations d{trajectories, {}, labels, {}};
            experiments::write_demonstrations(d, *e.env, p.parent_path().empty() ? "." : p.parent_path().string(),
                                              p.stem().string());
          },
          py::arg("trajectories"), py::arg("labels"), py::arg("path"))
      .def(
          "train",
          [](const EnvCore& e, const py::object& demos_object, const std::optional<Policy>& policy, const TrainArgs& args,
             const py::object& callback) {
            const experiments::TrainOptions o = train_options(args);
            experiments::Demonstrations d;
            if (is_path(demos_object)) {
              d = demonstrations_at(*e.env, path_string(demos_object));
            } else {
              for (const py::handle item : demos_object) {
                d.trajectories.push_back(item.cast<env::Trajectory>());
                d.labels.push_back(py::hasattr(item, "label") && !item.attr("label").is_none() ? py::str(item.attr("label"))
                                                                                            : py::str("demo"));
              }
            }
            const env::Environment& environment = *e.env;
            return train_from_python(env::spaces_of(environment), d, policy, o, callback,
                                     [&environment](const algo::GaussianMlp& p, const algo::RolloutBatchOptions& ro) {
                                       return algo::collect_rollouts(environment, p, ro);
                                     });
          },
          py::arg("demos"), py::arg("policy"), py::arg("args"), py::arg("callback"));

  py::class_<TrainArgs>(m, "_TrainArgs")
      .def(py::init([](const std::string& options_json, std::optional<std::string> checkpoint, bool resume) {
             return TrainArgs{train_run_options(options_json), std::move(checkpoint), resume};
           }),
           py::arg("options"), py::arg("checkpoint"), py::arg("resume"));
  m.def(
      "_environment_ids", [] { return experiments::environment_ids(); },
      "The ids of the registered environments (psd.envs.make takes them).");
  m.def(
      "_train_run_options", [](const std::string& text) { return nlohmann::json(train_run_options(text)).dump(); },
      py::arg("options"), "psd.TrainConfig's options read and written back by the library (as psd train --config reads them).");

  py::class_<algo::EpisodeActor>(m, "_EpisodeActor")
      .def(py::init([](const Policy& policy, std::uint64_t seed, std::uint64_t episode, bool deterministic) {
             return algo::EpisodeActor(policy.net, seed, episode, deterministic);
           }),
           py::arg("policy"), py::arg("seed"), py::arg("episode"), py::arg("deterministic") = false)
      .def(
          "act",
          [](algo::EpisodeActor& actor, const py::handle& obs_object) {
            const Vector o = to_vector(obs_object, "observation");
            if (o.size() != actor.observation_size())
              throw InvalidArgument(fmt::format("observation: expected {} values, got {}", actor.observation_size(), o.size()));
            const VectorF of = o.cast<float>();
            py::array_t<float> out(actor.action_size());
            actor.act(of.data(), out.mutable_data());
            return out;
          },
          py::arg("observation"));
  m.def(
      "_behavior_cloning",
      [](const std::vector<env::Trajectory>& demos, int observation_size, int action_size, const std::string& options_json) {
        algo::BehaviorCloningOptions o;
        try {
          o = nlohmann::json::parse(options_json).get<algo::BehaviorCloningOptions>();
        } catch (const nlohmann::json::exception& e) {
          throw InvalidArgument(std::string("behavior_cloning: ") + e.what());
        }
        if (observation_size < 1 || action_size < 1)
          throw InvalidArgument("behavior_cloning: the observation and action sizes must be >= 1");
        for (int h : o.hidden)
          if (h < 1) throw InvalidArgument("behavior_cloning: hidden sizes must be >= 1, got " + std::to_string(h));
        ReleasedGil release;
        return Policy{algo::behavior_cloning(demos, observation_size, action_size, o).policy, Rng(0)};
      },
      py::arg("demos"), py::arg("observation_size"), py::arg("action_size"), py::arg("options"));
  m.def(
      "_episode_seed", [](std::uint64_t seed, std::uint64_t episode) { return Rng::child(seed, 2 * episode).next_u64(); },
      py::arg("seed"), py::arg("episode"), "The reset seed of episode `episode` of a rollout batch seeded `seed`.");

  m.def(
      "_train_external",
      [](int observation_size, int action_size, std::vector<std::string> feature_names,
         const std::vector<env::Trajectory>& demos, const std::vector<std::string>& labels, const std::optional<Policy>& policy,
         const TrainArgs& args, const py::object& callback, const py::object& collect) {
        const experiments::TrainOptions o = train_options(args);
        // the caller's environment steps in Python: psd knows it by its spaces alone
        const env::Spaces spaces{observation_size, action_size, std::move(feature_names)};
        const experiments::Demonstrations d{demos, {}, labels, {}};
        // the rollouts: psd.train's Python loop over the caller's environment, under the GIL
        const algo::RolloutFunction rollouts_of = [&](const algo::GaussianMlp& p, const algo::RolloutBatchOptions& ro) {
          py::gil_scoped_acquire acquire;
          const py::object out = collect(Policy{p, Rng(0)}, ro.seed, ro.episodes);
          return out.cast<std::vector<env::Trajectory>>();
        };
        return train_from_python(spaces, d, policy, o, callback, rollouts_of);
      },
      py::arg("observation_size"), py::arg("action_size"), py::arg("feature_names"), py::arg("demos"),
      py::arg("labels"), py::arg("policy"), py::arg("args"), py::arg("callback"), py::arg("collect"));
}

}  // namespace psd::python
