// The one runner of the policy-model experiments (Section 4.3, Table 2).
#include "psd/experiments/policy_experiment.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <optional>

#include "policy_baselines.hpp"
#include "policy_seed_run.hpp"
#include "policy_tables.hpp"
#include "psd/core/distributed.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/plot/figure.hpp"

namespace psd::experiments {

void PolicyExperimentOptions::validate() const {
  if (iterations < 1 || alpha_iterations < 1 || gail_iterations < 1 || rollouts < 1 || eval_rollouts < 1 || num_weights < 1 ||
      seeds < 1)
    throw InvalidArgument("PolicyExperimentOptions: seeds, iterations, alpha_iterations, gail_iterations, rollouts, "
                          "eval_rollouts and num_weights must be >= 1");
  if (jobs < 0) throw InvalidArgument("PolicyExperimentOptions.jobs must be >= 0");
  if (!(learning_rate > 0) || !(alpha_learning_rate > 0) || !(lambda > 0))
    throw InvalidArgument("PolicyExperimentOptions: learning_rate, alpha_learning_rate and lambda must be > 0");
  if (out_dir.empty()) throw InvalidArgument("PolicyExperimentOptions.out_dir is empty");
}

namespace {

std::string training_summary(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  return fmt::format(
      "{}{}; {} evaluation rollouts per policy scored against {} withheld demonstrations (training: {}), {} random "
      "reward weights. PSD: {} iterations, PSD-alpha*: {} (alpha {}, learning rate {}), Adam learning rate {}, lambda {}, {} "
      "rollouts per iteration, {} features; GAIL, RAIL and each InfoGAIL* mode: {} iterations of {} rollouts. Table cells "
      "are means ± standard deviations over the seeds; the figures show seed {}.\n\n",
      o.seeds == 1 ? fmt::format("Seed {}", o.seed) : fmt::format("Seeds {}..{}", o.seed, o.seed + static_cast<std::uint64_t>(o.seeds) - 1),
      o.quick ? " (--quick)" : "", o.eval_rollouts,
      x.withheld.trajectories.size(), x.demos.trajectories.size(), o.num_weights, o.iterations, o.alpha_iterations,
      o.alpha_update == algo::AlphaUpdate::kAscent ? "ascended" : "descended", o.alpha_learning_rate, o.learning_rate, o.lambda,
      o.rollouts, o.standardize_features ? "standardised (K / sigma_k)" : "raw", o.gail_iterations, x.baseline_rollouts, o.seed);
}

// "holds on the mean; on 2 of 3 seeds"
std::string claim_lines(const std::vector<Claim>& mean, const std::vector<std::vector<Claim>>& seeds) {
  std::string s;
  for (std::size_t c = 0; c < mean.size(); ++c) {
    int held = 0;
    for (const auto& seed : seeds) held += seed[c].holds ? 1 : 0;
    s += fmt::format("- {}: {} on the mean; holds on {} of {} seeds.\n", mean[c].text, mean[c].holds ? "holds" : "does not hold",
                     held, seeds.size());
  }
  return s;
}

}  // namespace

PolicyExperimentReport run_policy_experiment(const PolicyExperiment& x, const PolicyExperimentOptions& in) {
  PolicyExperimentOptions o = in;
  o.validate();
  if (!x.env || !x.share || x.demos.trajectories.empty() || x.withheld.trajectories.empty())
    throw InvalidArgument("PolicyExperiment: needs an environment, training and withheld demonstrations and a share function");
  if (o.quick) {
    o.iterations = o.alpha_iterations = x.quick.iterations;
    o.gail_iterations = x.quick.gail_iterations;
    o.eval_rollouts = x.quick.eval_rollouts;
    o.num_weights = x.quick.num_weights;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> features = x.env->feature_names();
  PolicyExperimentReport rep;
  auto write = [&](const std::string& name, const std::string& text) {
    write_file_atomic(o.out_dir + "/" + name, text);
    rep.files.push_back(o.out_dir + "/" + name);
  };
  // the seeds from the work queue: one at a time per process (each trains
  // its learners on the process's threads), across MPI ranks when there are
  // several; the root collects them and alone writes the outputs
  const auto comm = distributed::Communicator::world();
  const auto seed_of = [&](std::size_t i) { return o.seed + static_cast<std::uint64_t>(i); };
  // seed 0's files at the top of out_dir (as a one-seed run), the others in seed_<seed>/
  const auto dir_of = [&](std::size_t i) { return i == 0 ? o.out_dir : fmt::format("{}/seed_{}", o.out_dir, seed_of(i)); };
  std::vector<SeedRun> seeds(static_cast<std::size_t>(o.seeds));
  int seeds_done = 0;
  distributed::run_work_queue(
      comm, seeds.size(), 1,
      [&](std::size_t i) {
        const std::string label = o.seeds > 1 ? fmt::format("seed {}: ", seed_of(i)) : "";
        return encode(run_seed(x, o, seed_of(i), dir_of(i), label, i == 0));
      },
      [&](std::size_t i, std::string&& bytes) {
        seeds[i] = decode_seed_run(bytes);
        std::filesystem::create_directories(dir_of(i));
        // each seed's files and table as soon as it is done, so that a long run shows its results early
        for (const TextFile& f : seeds[i].files) write_file_atomic(dir_of(i) + "/" + f.name, f.text);
        if (o.seeds > 1)
          write_file_atomic(fmt::format("{}/table2_{}_seed_{}.csv", o.out_dir, x.table_stem, seed_of(i)),
                            table_csv(seeds[i].table, features, x.share_column));
        if (o.on_progress && comm.size() > 1) o.on_progress("seeds done", ++seeds_done, o.seeds, "");
      });
  if (!comm.is_root()) return rep;  // the other ranks only ran seeds
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    rep.per_seed.push_back(seeds[i].table);
    for (const TextFile& f : seeds[i].files) rep.files.push_back(dir_of(i) + "/" + f.name);
    if (o.seeds > 1) rep.files.push_back(fmt::format("{}/table2_{}_seed_{}.csv", o.out_dir, x.table_stem, seed_of(i)));
  }
  rep.table = mean_over_seeds(rep.per_seed);

  // outputs
  write("table2_" + x.table_stem + ".csv", table_csv(rep.table, features, x.share_column));
  write("table2_" + x.table_stem + ".md", table_markdown(rep.table, features, x.share_label));
  if (x.figures)
    for (auto& f : x.figures(o.out_dir, seeds.front().rollouts)) rep.files.push_back(std::move(f));
  const std::vector<plot::Panel>& curves = seeds.front().curves;
  const int columns = std::min<int>(3, static_cast<int>(curves.size()));
  const int rows = (static_cast<int>(curves.size()) + columns - 1) / columns;
  plot::save_figure(o.out_dir + "/training_curves", curves, columns, 600 * columns, 450 * rows);
  for (const char* ext : {".png", ".svg"}) rep.files.push_back(o.out_dir + "/training_curves" + ext);

  // summary: what holds, on the mean and per seed
  std::string sum = "# " + x.title + " (Section 4.3): what holds here\n\n" + training_summary(x, o);
  sum += table_markdown(rep.table, features, x.share_label) + "\n";
  const auto all_claims = [&](const std::vector<PolicyRow>& table) {
    std::vector<Claim> c = x.claims ? x.claims(table) : std::vector<Claim>{};
    for (auto& b : baseline_claims(table, x.share_name)) c.push_back(std::move(b));
    return c;
  };
  std::vector<std::vector<Claim>> per_seed_claims;
  for (const auto& t : rep.per_seed) per_seed_claims.push_back(all_claims(t));
  sum += claim_lines(all_claims(rep.table), per_seed_claims);
  if (x.noisy) {
    std::vector<std::vector<PolicyRow>> noisy;
    for (const auto& s : seeds) noisy.push_back(s.noisy);
    const std::vector<PolicyRow> n = mean_over_seeds(noisy);
    sum += fmt::format("- Noisy training demonstrations (Figure 12), scored against the withheld set: BC min/avg Pareto "
                       "{:.3f}/{:.3f}, PSD {:.3f}/{:.3f}; strict stochastic {:.3f} vs {:.3f} (means over seeds).\n",
                       n[0].pareto_min, n[0].pareto_avg, n[1].pareto_min, n[1].pareto_avg, n[0].strict_rate, n[1].strict_rate);
  }
  sum += "\n" + x.closing_note + "\n";
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sum += fmt::format("\nRun time: {:.1f} s.\n", rep.seconds);
  rep.summary = sum;
  write("summary.md", sum);
  return rep;
}

}  // namespace psd::experiments
