// psd: imitation learning with pluralistic stochastic dominance.
// One try block: exit 0 on success, 2 on usage or input errors, 3 when an
// output cannot be written (a full disk, a folder without write permission),
// 1 otherwise.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <iostream>

#include "commands.hpp"
#include "psd/core/distributed.hpp"
#include "psd/core/error.hpp"
#include "psd/experiments/builtin_environments.hpp"

namespace {
// One line on standard error, then the exit status. Under mpirun with
// several ranks the other ranks may be waiting for this one in a
// collective, so the whole job ends here (MPI_Abort with the same status);
// ranks other than 0 name themselves.
int fail(int code, const char* kind, const char* message) {
  const psd::distributed::Communicator world = psd::distributed::Communicator::world();
  // one write, so that the ranks' lines do not interleave
  const std::string rank = world.rank() > 0 ? "rank " + std::to_string(world.rank()) + ": " : "";
  std::cerr << ("psd: " + rank + kind + message + "\n") << std::flush;
  psd::distributed::abort_job(world, code);
  return code;
}
}  // namespace

int main(int argc, char** argv) {
  // MPI when started by mpirun or srun (and psd was built with it); otherwise one process
  const psd::distributed::Session mpi(&argc, &argv);
  // the environments the subcommands look up by name
  psd::experiments::register_builtin_environments();
  CLI::App app{
      "psd: pluralistic stochastic dominance for imitation learning.\n"
      "Evaluates imitator trajectories against demonstrations by Pareto dominance,\n"
      "stochastic dominance (Def. 2.4), matched subdominance (eq. 8) and the\n"
      "pluralistic stochastic subdominance of Def. 3.2; fits the eq. (9) imitator;\n"
      "reproduces the paper's experiments. See docs/math.md."};
  app.require_subcommand(1);
  app.footer(psd::distributed::built_with_mpi()
                 ? "MPI: available. Under mpirun -np R, psd reproduce hands its splits or learners to the ranks and psd train\n"
                   "collects each iteration's rollouts on all of them (docs/scaling.md)."
                 : "MPI: not available (this psd was built without MPI; install libopenmpi-dev and rebuild).");
  app.set_version_flag("--version", "psd 0.1.0");
  // usage errors on one line, as every other error
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string("psd: error: ") + e.what() + " (see --help)\n"; });
  psd::cli::Runner runner;
  auto* evaluate = app.add_subcommand("evaluate", "Evaluate an imitator sample set against demonstrations");
  auto run_evaluate = psd::cli::add_evaluate(*evaluate);
  auto* match = app.add_subcommand("match", "Solve the matched subdominance transport of eq. (8) and write the plan");
  auto run_match = psd::cli::add_match(*match);
  auto* bound = app.add_subcommand("bound", "Generalisation bound of Theorem 3.8");
  auto run_bound = psd::cli::add_bound(*bound);
  auto* certify = app.add_subcommand("certify", "Theorem 3.8 as a certificate: PSD over the demonstrator population");
  auto run_certify = psd::cli::add_certify(*certify);
  auto* fit = app.add_subcommand("fit", "Fit the fully realizable PSD imitator of Def. 3.7 / eq. (9) over candidates");
  auto run_fit = psd::cli::add_fit(*fit);
  auto* reproduce = app.add_subcommand("reproduce", "Run one of the paper's experiments and write its tables and figures");
  auto run_reproduce = psd::cli::add_reproduce(*reproduce);
  auto* generate = app.add_subcommand("generate", "Regenerate a shipped data set");
  auto run_generate = psd::cli::add_generate(*generate);
  auto* study = app.add_subcommand("study", "Studies of the paper's readings: table2 (docs/readings.md)");
  auto run_study = psd::cli::add_study(*study);
  auto* rollout = app.add_subcommand("rollout", "Sample rollouts of a saved policy and write their features");
  auto run_rollout = psd::cli::add_rollout(*rollout);
  auto* train = app.add_subcommand("train", "Train a policy with PSD (Algorithm 1) on a built-in environment");
  auto run_train = psd::cli::add_train(*train);
  auto* aggregate = app.add_subcommand("aggregate", "Per-seed tables to means, medians and IQMs with bootstrap intervals");
  auto run_aggregate = psd::cli::add_aggregate(*aggregate);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (evaluate->parsed()) return run_evaluate();
    if (match->parsed()) return run_match();
    if (bound->parsed()) return run_bound();
    if (certify->parsed()) return run_certify();
    if (fit->parsed()) return run_fit();
    if (reproduce->parsed()) return run_reproduce();
    if (generate->parsed()) return run_generate();
    if (study->parsed()) return run_study();
    if (rollout->parsed()) return run_rollout();
    if (train->parsed()) return run_train();
    if (aggregate->parsed()) return run_aggregate();
    return 2;
  } catch (const psd::cli::UsageError& e) {
    return fail(2, "error: ", e.what());
  } catch (const psd::InputError& e) {
    return fail(2, "error: ", e.what());
  } catch (const psd::InvalidArgument& e) {
    return fail(2, "error: ", e.what());
  } catch (const psd::OutputError& e) {
    return fail(3, "error: ", e.what());
  } catch (const psd::NumericalError& e) {
    return fail(1, "error: ", e.what());
  } catch (const std::exception& e) {
    return fail(1, "internal error: ", e.what());
  }
}
