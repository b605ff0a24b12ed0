// psd train: one run of policy-model PSD (Algorithm 1) on a built-in
// environment, from behaviour cloning or a saved policy. Under mpirun the
// ranks share each iteration's rollouts (data-parallel Algorithm 1).
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "progress.hpp"
#include "psd/algo/options_json.hpp"
#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/core/distributed.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/experiments/demonstrations.hpp"
#include "psd/experiments/run_config.hpp"
#include "psd/experiments/train.hpp"

namespace psd::cli {

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, 0, "cannot open policy file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

Runner add_train(CLI::App& app) {
  struct Args {
    experiments::TrainRunOptions run;  // what the run computes (config.json's options)
    std::string out = "psd_policy.json", log, log_format = "csv", checkpoint;
    bool resume = false;
  };
  auto args = std::make_shared<Args>();
  algo::PsdTrainerOptions& t = args->run.train.trainer;
  add_config_option(app, args->run, "train",
                    "Rerun from a train run's config (<out stem>.config.json); the flags given beside it override it");
  app.add_option("--env", args->run.env, "A registered environment (pointbot; reacher when built with MuJoCo)")
      ->check(kEnvironment)
      ->capture_default_str();
  add_env_option(app, args->run.env_options);
  app.add_option("--demos", args->run.demos,
                 "Demonstrations: <stem>.csv beside its <stem>_steps.csv, as psd generate writes them "
                 "(default: the shipped data/<env>/demos.csv)")
      ->check(CLI::ExistingFile);
  app.add_option("--init", args->run.init, "Initial policy (psd-gaussian-mlp-1 JSON); default: behaviour cloning on the demonstrations")
      ->check(CLI::ExistingFile);
  app.add_option("--bc-iterations", args->run.train.bc_iterations, "Behaviour-cloning Adam steps when there is no --init")
      ->check(kPositive)->capture_default_str();
  app.add_option("--hidden", args->run.train.hidden, "Hidden layer sizes of behaviour cloning's tanh policy (C: 64,64,64,64)")
      ->delimiter(',')
      ->check(kPositive)
      ->capture_default_str();
  app.add_option("--initial-std", args->run.train.initial_std, "Behaviour cloning's initial standard deviation of the actions")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option_function<std::string>(
         "--policy-std", [args](const std::string& v) { args->run.train.policy_std = algo::parse_policy_std(v); },
         "The policy's standard deviation: global (one parameter per action dimension) or state (a head of the network, "
         "as Appendix C describes it; docs/readings.md, policy-std)")
      ->check(CLI::IsMember({"global", "state"}))
      ->default_str(algo::to_string(args->run.train.policy_std));
  app.add_option("--iterations", t.iterations, "Algorithm 1 iterations (C.2: 2000)")->check(kPositive)->capture_default_str();
  app.add_option("--rollouts", t.rollouts, "Rollouts per iteration, shared among the MPI ranks (C.2: 30)")
      ->check(kPositive)->capture_default_str();
  app.add_option("--learning-rate", t.learning_rate, "Adam learning rate of the policy (C.2: 3e-5)")
      ->check(kPositive)->capture_default_str();
  app.add_option("--reg", t.lambda, "Quadratic regularisation weight lambda of the matching (C.2: 0.001)")
      ->check(kPositive)
      ->capture_default_str();
  add_deprecated_alias(app, "--lambda", "--reg", t.lambda)->check(kPositive);
  app.add_option("--margin", t.margin, "Subdominance margin beta (C.2: 0.001)")->check(kNonNegative)->capture_default_str();
  app.add_option_function<std::string>(
         "--signal", [&t](const std::string& text) { t.signal = algo::parse_psd_signal(text); },
         "Per-rollout signal: demo-normalization (eq. 10), weighted-best-match (eq. 11) or average-subdominance "
         "(subdominance minimisation)")
      ->check(library_check("SIGNAL", [](const std::string& text) { algo::parse_psd_signal(text); }))
      ->default_str(algo::to_string(t.signal));
  app.add_flag("--learn-alpha", t.learn_alpha, "PSD-alpha*: learn alpha jointly (Section 3.3)");
  app.add_option("--alpha-learning-rate", t.alpha_learning_rate, "Adam learning rate of alpha (C.2: 5e-4)")
      ->check(kPositive)->capture_default_str();
  app.add_option_function<std::string>(
         "--alpha-update", [&t](const std::string& text) { t.alpha_update = algo::parse_alpha_update(text); },
         "PSD-alpha*'s step on alpha: ascent (adversarial) or descent")
      ->check(library_check("DIRECTION", [](const std::string& text) { algo::parse_alpha_update(text); }))
      ->default_str("ascent");
  app.add_option_function<std::string>(
         "--alpha-selection",
         [&t](const std::string& text) { t.selection = nlohmann::json(text).get<algo::ModelSelection>(); },
         "PSD-alpha*'s kept policy: current (lowest objective at its own alpha, C.2) or uniform (lowest objective at "
         "the uniform alpha; docs/readings.md, alpha-selection)")
      ->check(CLI::IsMember({"current", "uniform"}))
      ->default_str(nlohmann::json(t.selection).get<std::string>());
  app.add_option("--seed", t.seed, "Seed of the rollouts (and of behaviour cloning)")->capture_default_str();
  app.add_option("--out", args->out, "The kept policy (lowest selection objective), psd-gaussian-mlp-1 JSON")->capture_default_str();
  app.add_option("--log", args->log,
                 "Per-iteration log (objective, Pareto dominance, mean features, alpha, times), a row appended and "
                 "flushed per iteration, rewritten whole at the end (resumed runs: with the checkpoint's iterations)");
  app.add_option("--log-format", args->log_format,
                 "csv (the experiments' progress_*.csv columns) or jsonl (one JSON object per line, the same keys, unrounded)")
      ->check(CLI::IsMember({"csv", "jsonl"}))
      ->capture_default_str();
  app.add_option("--checkpoint", args->checkpoint, "Checkpoint file (JSON), written every --checkpoint-every iterations");
  app.add_option("--checkpoint-every", t.checkpoint_every, "Iterations between checkpoints")->check(kPositive)->capture_default_str();
  app.add_flag("--resume", args->resume, "Continue from --checkpoint when it exists");
  return [args]() {
    const auto comm = distributed::Communicator::world();
    experiments::TrainRunOptions run = args->run;
    run.validate();
    algo::PsdTrainerOptions& o = run.train.trainer;
    o.communicator = comm;
    if (args->resume && args->checkpoint.empty()) throw UsageError("--resume needs --checkpoint");
    run.train.checkpoint_at(args->checkpoint, args->resume);
    const std::unique_ptr<env::Environment> env = make_environment(run.env, run.env_options);
    std::string& demos = run.demos;
    if (demos.empty()) {
      const std::string dir = find_data_dir(run.env);
      if (dir.empty()) throw UsageError("--demos: no shipped data/" + run.env + "/demos.csv found; pass --demos");
      demos = dir + "/demos.csv";
    }
    const std::filesystem::path path(demos);
    if (path.extension() != ".csv") throw UsageError("--demos " + demos + ": expected <stem>.csv");
    const experiments::Demonstrations d =
        experiments::read_demonstrations(*env, path.parent_path().string(), path.stem().string());
    std::optional<algo::GaussianMlp> init;
    if (!run.init.empty()) {
      try {
        init = algo::GaussianMlp::from_json(read_text(run.init));
      } catch (const InvalidArgument& e) {
        throw InputError(run.init, 0, 0, e.what());
      }
    }
    const experiments::TrainOptions& train = run.train;
    const bool root = comm.is_root();
    if (root)
      std::cerr << fmt::format("train: {} on {}, {} demonstrations from {}, {} rollouts per iteration on {} rank{}\n",
                               o.learn_alpha ? "PSD-alpha*" : "PSD", env->name(), d.trajectories.size(), demos, o.rollouts,
                               comm.size(), comm.size() > 1 ? "s" : "");
    const std::vector<std::string> names = env->feature_names();
    const bool jsonl = args->log_format == "jsonl";
    const auto row = [&](const algo::IterationLog& l) { return jsonl ? algo::progress_jsonl_row(l, names) : algo::progress_csv_row(l); };
    // the log as it grows, one flushed row per iteration (on the root)
    std::ofstream live;
    if (root && !args->log.empty()) {
      live.open(args->log, std::ios::trunc);
      if (!live) throw OutputError(args->log, "cannot write the log");
      if (!jsonl) live << algo::progress_csv_header(names) << std::flush;
    }
    ProgressLine progress("train");
    const algo::PsdTrainResult r = experiments::train_on_demonstrations(*env, d, init, train, [&](const algo::IterationLog& l, const algo::GaussianMlp&) {
      progress.update(l.iteration + 1, o.iterations,
                      fmt::format("objective {:.4f}  best {:.4f}  Pareto min {:.2f}", l.objective, l.best_objective, l.pareto_min));
      if (live.is_open()) live << row(l) << std::flush;
      return algo::IterationControl::kContinue;
    });
    progress.finish();
    if (!root) return 0;  // the root writes the outputs
    write_file_atomic(args->out, r.best_policy.to_json());
    // the run's description beside the policy: <out stem>.config.json
    std::vector<std::string> read = d.files;
    if (!run.init.empty()) read.push_back(run.init);
    const std::filesystem::path out(args->out);
    const std::string config = (out.parent_path() / (out.stem().string() + ".config.json")).string();
    write_file_atomic(config, experiments::train_config(run, read).dump(2) + "\n");
    if (!args->log.empty()) {
      live.close();
      std::string whole = jsonl ? "" : algo::progress_csv_header(names);
      for (const algo::IterationLog& l : r.log) whole += row(l);
      write_file_atomic(args->log, whole);  // every iteration, those restored from a checkpoint included
    }
    std::cout << fmt::format("best iteration {} of {} (selection objective {:.6g}); wrote {}{}, {}\n", r.best_iteration,
                             o.iterations, r.best_objective, args->out, args->log.empty() ? "" : ", " + args->log, config);
    return 0;
  };
}

}  // namespace psd::cli
