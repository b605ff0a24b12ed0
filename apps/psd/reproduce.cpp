// psd reproduce <experiment> and psd study table2 (psd generate: generate.cpp).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>

#include "commands.hpp"
#include "progress.hpp"
#include "psd/core/distributed.hpp"
#include "psd/core/error.hpp"
#include "psd/experiments/lava_world.hpp"
#include "psd/experiments/readings.hpp"
#include "psd/experiments/registry.hpp"
#include "psd/experiments/run_config.hpp"
#include "psd/experiments/study.hpp"

namespace psd::cli {

namespace {

void print_report(const std::string& summary, const std::vector<std::string>& files) {
  std::cout << summary << "\nwrote:";
  for (const auto& f : files) std::cout << " " << f;
  std::cout << "\n";
}

// --reading KEY=VALUE: checked by CLI11 against the catalogue (one-line
// message naming the key and its values); the experiment checks that it has
// the switch before any work.
const CLI::Validator kReading(
    [](std::string& text) {
      try {
        experiments::Readings r;
        r.set(text);
        return std::string();
      } catch (const InvalidArgument& e) {
        return std::string(e.what());
      }
    },
    "KEY=VALUE");

void add_reading_option(CLI::App& app, experiments::Readings& readings, experiments::ReadingScope scope) {
  app.add_option_function<std::vector<std::string>>(
         "--reading",
         [&readings](const std::vector<std::string>& values) {
           for (const auto& v : values) readings.set(v);
         },
         "A reading of the paper other than the headline (docs/readings.md); repeatable:\n" + experiments::readings_help(scope))
      ->check(kReading)
      ->take_all();
}

// The options of a policy-model experiment, bound into its options struct
// with CLI11's validators; defaults are the experiment's.
void add_policy_options(CLI::App& app, experiments::PolicyExperimentOptions& o, experiments::ReadingScope scope,
                        const std::string& command) {
  add_config_option(app, o, command, "Rerun from a run's config.json (its options; the flags given beside it override them)");
  add_reading_option(app, o.readings, scope);
  app.add_option("--out", o.out_dir, "Output folder")->capture_default_str();
  app.add_option("--data", o.data_dir, "Folder with the demonstration files (default: the shipped data/)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--seed", o.seed, "Seed of every random choice (named child streams)")->capture_default_str();
  app.add_option("--seeds", o.seeds, "Runs with seeds S, S+1, ...: the table holds their mean and standard deviation")
      ->check(kPositive)->capture_default_str();
  CLI::Option* quick = app.add_flag("--quick", o.quick,
                                    "Reduced budgets that finish in seconds (iterations, evaluation rollouts and weights: "
                                    "not with an explicit --iterations, --alpha-iterations, --gail-iterations, "
                                    "--eval-rollouts or --weights)");
  app.add_option("--jobs", o.jobs, "Learners trained at once (0: all cores); results do not depend on it")
      ->check(kNonNegative)->capture_default_str();
  app.add_option("--iterations", o.iterations, "PSD and subdominance-minimisation iterations of Algorithm 1")
      ->check(kPositive)->capture_default_str();
  app.add_option("--alpha-iterations", o.alpha_iterations, "PSD-alpha* iterations")->check(kPositive)->capture_default_str();
  app.add_option("--gail-iterations", o.gail_iterations, "Iterations of GAIL, RAIL and each InfoGAIL* mode")
      ->check(kPositive)->capture_default_str();
  app.add_option("--learning-rate", o.learning_rate, "Adam learning rate of the policy (PSD runs)")
      ->check(kPositive)->capture_default_str();
  app.add_option("--alpha-learning-rate", o.alpha_learning_rate, "Adam learning rate of alpha (PSD-alpha*)")
      ->check(kPositive)->capture_default_str();
  app.add_option_function<std::string>(
         "--alpha-update",
         [&o](const std::string& v) { o.readings.set("alpha-update=" + v); },
         "PSD-alpha*'s step on alpha: ascent (adversarial, the default) or descent; the ablation row has the other "
         "(the same as --reading alpha-update=...)")
      ->check(CLI::IsMember({"ascent", "descent"}))
      ->default_str("ascent");
  app.add_option("--reg", o.lambda, "Quadratic regularisation weight lambda of the matching")->check(kPositive)->capture_default_str();
  add_deprecated_alias(app, "--lambda", "--reg", o.lambda)->check(kPositive);
  app.add_flag_callback(
      "--standardize-features", [&o] { o.readings.set("train-features=standardized"); },
      "The Algorithm 1 runs scale feature k by K / sigma_k of the training demonstrations (the paper: raw; the same as "
      "--reading train-features=standardized)");
  app.add_option("--rollouts", o.rollouts, "Rollouts per PSD iteration")->check(kPositive)->capture_default_str();
  app.add_option("--eval-rollouts", o.eval_rollouts, "Rollouts per policy for the evaluation")
      ->check(kPositive)->capture_default_str();
  app.add_option("--weights", o.num_weights, "Random simplex reward weights for the dominance rate")
      ->check(kPositive)->capture_default_str();
  app.add_flag("--resume", o.resume, "Continue from the checkpoints in <out>/checkpoints");
  app.add_option("--cache", o.cache_dir,
                 "Folder of finished learner units: a unit this build computed with the same inputs is read, not trained");
  app.add_flag("--reuse-units-across-builds", o.reuse_units_across_builds,
               "With --cache: also read units that another build of psd (other code) computed; counted, printed and "
               "recorded in config.json");
  // --quick sets these budgets: an explicit one beside it is refused, never silently replaced
  for (const char* budget : {"--iterations", "--alpha-iterations", "--gail-iterations", "--eval-rollouts", "--weights"})
    quick->excludes(app.get_option(budget));
  // the same when quick comes from --config
  app.parse_complete_callback([&app, &o] {
    if (!o.quick) return;
    for (const char* budget : {"--iterations", "--alpha-iterations", "--gail-iterations", "--eval-rollouts", "--weights"})
      if (app.count(budget) > 0)
        throw CLI::ValidationError(budget, "the config's quick (its reduced budgets) would replace it; set \"quick\": false there");
  });
}

// Under mpirun only the root reports: the other ranks compute units for it.
bool reporting_rank() { return distributed::Communicator::world().is_root(); }

// Runs a policy-model experiment with a progress line and prints its summary.
template <class Run>
int run_policy(const std::string& name, experiments::PolicyExperimentOptions o, const Run& run) {
  if (!reporting_rank()) {
    run(o);
    return 0;
  }
  std::cerr << name << ": data " << (o.data_dir.empty() ? "regenerated in memory" : o.data_dir) << ", output " << o.out_dir << "\n";
  ProgressLine progress(name);
  // each learner's ETA from its own rate since its first report (learners run one after another or side by side)
  struct Seen {
    double seconds;
    int done;
  };
  std::map<std::string, Seen> first;
  std::mutex mutex;
  o.on_progress = [&](const std::string& learner, int it, int total, const std::string& detail) {
    std::lock_guard<std::mutex> lock(mutex);
    const Seen& f = first.try_emplace(learner, Seen{progress.seconds(), it}).first->second;
    const double eta = it > f.done ? (progress.seconds() - f.seconds) / (it - f.done) * (total - it) : 0.0;
    progress.update(it, total, learner + "  " + detail, eta);
  };
  const auto rep = run(o);
  progress.finish();
  print_report(rep.summary, rep.files);
  if (!o.cache_dir.empty())
    std::cerr << fmt::format("{}: units {} trained, {} read from {}{}\n", name, rep.units.computed,
                             rep.units.reused + rep.units.reused_other_build, o.cache_dir,
                             o.reuse_units_across_builds
                                 ? fmt::format(" ({} of them computed by another build: --reuse-units-across-builds)",
                                               rep.units.reused_other_build)
                                 : "");
  return 0;
}

// The data folder of a registered environment's experiment: the given one,
// else the shipped data/<id>/; a UsageError when the experiment needs files and none are there.
std::string experiment_data_dir(const experiments::EnvironmentEntry& e, const std::string& given) {
  const std::string dir = given.empty() ? find_data_dir(e.id) : given;
  if (e.needs_data_files && (dir.empty() || !std::filesystem::exists(dir + "/demos.csv")))
    throw UsageError(e.id + ": no demonstrations found (data/" + e.id + "/demos.csv); run psd generate " + e.id +
                     " or pass --data");
  return dir;
}

int run_environment_command(const std::string& id, experiments::PolicyExperimentOptions o) {
  const experiments::EnvironmentEntry& e = experiments::find_environment(id);
  o.validate();  // every option and reading before any work or output
  o.readings.validate(e.readings);
  o.data_dir = experiment_data_dir(e, o.data_dir);
  return run_policy(id, o, [&id](const experiments::PolicyExperimentOptions& options) {
    return experiments::run_environment_experiment(id, options);
  });
}

int run_lava_world_command(experiments::LavaWorldOptions o) {
  if (o.data_dir.empty()) o.data_dir = find_data_dir("lava_world");
  if (!reporting_rank()) {
    experiments::run_lava_world(o);
    return 0;
  }
  std::cerr << "lava-world: data " << (o.data_dir.empty() ? "regenerated in memory" : o.data_dir) << ", output "
            << o.out_dir << "\n";
  ProgressLine progress("lava-world splits");
  o.on_progress = [&progress](int done, int total) { progress.update(done, total); };
  const auto rep = experiments::run_lava_world(o);
  progress.finish();
  print_report(rep.summary, rep.files);
  return 0;
}


}  // namespace

Runner add_reproduce(CLI::App& app) {
  // an experiment, or --config alone: the experiment its config.json names
  app.require_subcommand(0, 1);
  struct Rerun {
    std::string config, out;
  };
  auto rerun = std::make_shared<Rerun>();
  app.add_option("--config", rerun->config,
                 "Rerun the experiment of a run's config.json with its options (psd reproduce --config FILE [--out DIR])")
      ->check(CLI::ExistingFile);
  app.add_option("--out", rerun->out, "With --config: the output folder (default: the config's)");
  auto lava = std::make_shared<experiments::LavaWorldOptions>();

  auto* lw = app.add_subcommand("lava-world", "Table 1 and Figures 4-6 (Section 4.2): PSD against MaxEnt IRL, LPAL and BROIL");
  lava->out_dir = "results/lava_world";
  add_config_option(*lw, *lava, "reproduce lava-world", "Rerun from a run's config.json (its options; the flags given beside it override them)");
  lw->add_option("--out", lava->out_dir, "Output folder")->capture_default_str();
  lw->add_option("--data", lava->data_dir, "Folder with candidates.csv and demos.csv (default: the shipped data/)")
      ->check(CLI::ExistingDirectory);
  lw->add_option("--seed", lava->seed, "Seed of splits, random reward weights and MCMC chains")->capture_default_str();
  CLI::Option* lava_quick =
      lw->add_flag("--quick", lava->quick, "Reduced budget that finishes in seconds (3 splits, 200 weights; not with --splits or --weights)");
  lw->add_option("--jobs", lava->jobs, "Worker threads (0: all cores); results do not depend on it")
      ->check(kNonNegative)->capture_default_str();
  lw->add_option("--splits", lava->splits, "Random 12 + 12 train/test splits")->check(kPositive)->capture_default_str();
  lw->add_option("--weights", lava->num_weights, "Random simplex reward weights for the dominance rate")
      ->check(kPositive)->capture_default_str();
  for (const char* budget : {"--splits", "--weights"}) lava_quick->excludes(lw->get_option(budget));
  lw->add_option("--broil-lambda", lava->broil_lambda, "BROIL's weight of the expected return")
      ->check(in_range(0.0, 1.0))->capture_default_str();
  lw->add_option("--broil-alpha", lava->broil_alpha, "BROIL's CVaR level in [0, 1)")
      ->check(in_range(0.0, 1.0, true))->capture_default_str();
  // one subcommand per registered environment with a policy experiment
  struct PolicyCommand {
    std::string id;
    CLI::App* app;
    std::shared_ptr<experiments::PolicyExperimentOptions> options;
  };
  std::vector<PolicyCommand> policies;
  std::string names = "lava-world";
  for (const std::string& id : experiments::environment_ids()) {
    const experiments::EnvironmentEntry& e = experiments::find_environment(id);
    if (!e.experiment) continue;
    PolicyCommand c{id, app.add_subcommand(id, e.help), std::make_shared<experiments::PolicyExperimentOptions>(e.defaults())};
    add_policy_options(*c.app, *c.options, e.readings, "reproduce " + id);
    policies.push_back(std::move(c));
    names += ", " + id;
  }

  return [=]() {
    bool named = lw->parsed();
    for (const PolicyCommand& c : policies) named = named || c.app->parsed();
    if (named && !(rerun->config.empty() && rerun->out.empty()))
      throw UsageError("reproduce: with an experiment named, give --config and --out after its name");
    for (const PolicyCommand& c : policies)
      if (c.app->parsed()) return run_environment_command(c.id, *c.options);
    if (lw->parsed()) return run_lava_world_command(*lava);
    // psd reproduce --config FILE [--out DIR]: the experiment the file names
    if (rerun->config.empty()) throw UsageError("reproduce: name an experiment (" + names + ") or give --config");
    const nlohmann::json config = load_config(rerun->config, "");
    const std::string command = config["command"].get<std::string>();
    const auto options = [&](auto base) {
      try {
        auto o = experiments::options_from_json(config["options"], base);
        if (!rerun->out.empty()) o.out_dir = rerun->out;
        return o;
      } catch (const InvalidArgument& e) {
        throw InputError(rerun->config, 0, 0, e.what());
      }
    };
    if (command == "reproduce lava-world") return run_lava_world_command(options(experiments::LavaWorldOptions{}));
    for (const PolicyCommand& c : policies)
      if (command == "reproduce " + c.id) return run_environment_command(c.id, options(experiments::find_environment(c.id).defaults()));
    throw InputError(rerun->config, 0, 0, "cannot rerun '" + command + "' with psd reproduce");
  };
}

Runner add_study(CLI::App& app) {
  app.require_subcommand(1);
  auto* t2 = app.add_subcommand("table2",
                                "Table 2 under the headline reading, each reading of docs/readings.md alone and the all-literal "
                                "combination: study.csv, study_claims.csv, study.md, study_claims.png/.svg");
  struct Args {
    std::string env, out, data_dir;
    std::uint64_t seed = 0;
    int seeds = 10, jobs = 0, iterations = 0, alpha_iterations = 0, gail_iterations = 0, eval_rollouts = 0, weights = 0;
    bool quick = false, reuse_units_across_builds = false;
    std::vector<std::string> readings;
  };
  auto a = std::make_shared<Args>();
  std::vector<std::string> ids;  // the registered environments with a policy experiment
  for (const std::string& id : experiments::environment_ids())
    if (experiments::find_environment(id).experiment) ids.push_back(id);
  a->env = ids.empty() ? "" : ids.front();
  t2->add_option("--env", a->env, "The environment: " + fmt::format("{}", fmt::join(ids, " or ")))
      ->check(CLI::IsMember(ids))
      ->capture_default_str();
  t2->add_option("--out", a->out, "Output folder (default results/study_<env>); each reading in its own subfolder, units "
                                  "cached in <out>/cache");
  t2->add_option("--data", a->data_dir, "Folder with the demonstration files (default: the shipped data/)")
      ->check(CLI::ExistingDirectory);
  t2->add_option("--seed", a->seed, "First seed")->capture_default_str();
  t2->add_option("--seeds", a->seeds, "Seeds per reading")->check(kPositive)->capture_default_str();
  t2->add_option("--readings", a->readings,
                 "Only these study readings, comma-separated (headline, KEY=VALUE, all-literal; default: all)")
      ->delimiter(',');
  CLI::Option* study_quick = t2->add_flag(
      "--quick", a->quick,
      "The experiments' reduced budgets (not with an explicit --iterations, --alpha-iterations, --gail-iterations, "
      "--eval-rollouts or --weights)");
  t2->add_option("--jobs", a->jobs, "Learners trained at once (0: all cores)")->check(kNonNegative)->capture_default_str();
  t2->add_option("--iterations", a->iterations, "PSD iterations (default: the experiment's)")->check(kPositive);
  t2->add_option("--alpha-iterations", a->alpha_iterations, "PSD-alpha* iterations (default: the experiment's)")->check(kPositive);
  t2->add_option("--gail-iterations", a->gail_iterations, "GAIL, RAIL, InfoGAIL* iterations (default: the experiment's)")
      ->check(kPositive);
  t2->add_option("--eval-rollouts", a->eval_rollouts, "Evaluation rollouts per policy (default: the experiment's)")->check(kPositive);
  t2->add_option("--weights", a->weights, "Random reward weights (default: the experiment's)")->check(kPositive);
  t2->add_flag("--reuse-units-across-builds", a->reuse_units_across_builds,
               "Also read the units in <out>/cache that another build of psd (other code) computed; counted, printed and "
               "recorded in each reading's config.json");
  for (const char* budget : {"--iterations", "--alpha-iterations", "--gail-iterations", "--eval-rollouts", "--weights"})
    study_quick->excludes(t2->get_option(budget));
  return [a]() {
    experiments::StudyOptions s;
    const experiments::EnvironmentEntry& e = experiments::find_environment(a->env);
    const std::string id = e.id;
    const experiments::ExperimentRunner run = [id](const experiments::PolicyExperimentOptions& options) {
      return experiments::run_environment_experiment(id, options);
    };
    s.experiment = e.defaults();
    s.scope = e.readings;
    s.title = e.title;
    s.only = a->readings;
    experiments::PolicyExperimentOptions& o = s.experiment;
    o.out_dir = a->out.empty() ? "results/study_" + a->env : a->out;
    o.data_dir = experiment_data_dir(e, a->data_dir);
    o.seed = a->seed;
    o.seeds = a->seeds;
    o.quick = a->quick;
    o.jobs = a->jobs;
    o.reuse_units_across_builds = a->reuse_units_across_builds;
    if (a->iterations) o.iterations = a->iterations;
    if (a->alpha_iterations) o.alpha_iterations = a->alpha_iterations;
    if (a->gail_iterations) o.gail_iterations = a->gail_iterations;
    if (a->eval_rollouts) o.eval_rollouts = a->eval_rollouts;
    if (a->weights) o.num_weights = a->weights;
    s.validate();  // every option and reading before any work
    if (!reporting_rank()) {
      experiments::run_study(s, run);
      return 0;
    }
    std::cerr << "study table2 (" << a->env << "): output " << o.out_dir << "\n";
    ProgressLine progress("study");
    std::mutex mutex;
    o.on_progress = [&](const std::string& learner, int it, int total, const std::string& detail) {
      std::lock_guard<std::mutex> lock(mutex);
      progress.update(it, total, learner + "  " + detail);
    };
    const auto rep = experiments::run_study(s, run);
    progress.finish();
    print_report(rep.markdown, rep.files);
    return 0;
  };
}

}  // namespace psd::cli
