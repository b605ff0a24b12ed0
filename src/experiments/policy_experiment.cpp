// The one runner of the policy-model experiments (Section 4.3, Table 2).
#include "psd/experiments/policy_experiment.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <optional>

#include "policy_baselines.hpp"
#include "policy_units.hpp"
#include "policy_tables.hpp"
#include "psd/core/distributed.hpp"
#include "psd/core/error.hpp"
#include "psd/core/file.hpp"
#include "psd/core/version.hpp"
#include "psd/experiments/run_config.hpp"
#include "psd/experiments/table2_claims.hpp"
#include "psd/plot/figure.hpp"
#include "unit_cache.hpp"

namespace psd::experiments {

const std::vector<env::Trajectory>& PolicyExperimentRollouts::at(const std::string& name) const {
  static const std::vector<env::Trajectory> none;
  const auto it = of.find(name);
  return it == of.end() ? none : it->second;
}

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
  const ReadingSettings read = o.readings.settings(o, x.readings_scope);
  return fmt::format(
      "{}{}; {} evaluation rollouts per policy scored against {} withheld demonstrations (training: {}), {} random "
      "reward weights. PSD: {} iterations, PSD-alpha*: {} (alpha {}, learning rate {}), Adam learning rate {}, lambda {} "
      "(matching weight {}), {} rollouts per iteration, {} features; GAIL, RAIL and each InfoGAIL* mode: {} iterations of {} "
      "rollouts. Table cells are means ± standard deviations over the seeds; the figures show seed {}.\n\nReadings "
      "(docs/readings.md): {}.\n\n",
      o.seeds == 1 ? fmt::format("Seed {}", o.seed) : fmt::format("Seeds {}..{}", o.seed, o.seed + static_cast<std::uint64_t>(o.seeds) - 1),
      o.quick ? " (--quick)" : "", o.eval_rollouts,
      x.withheld.trajectories.size(), x.demos.trajectories.size(), o.num_weights, o.iterations, o.alpha_iterations,
      read.alpha_update == algo::AlphaUpdate::kAscent ? "ascended" : "descended", o.alpha_learning_rate, o.learning_rate,
      o.lambda, read.matching_lambda, o.rollouts, read.standardize_features ? "standardised (K / sigma_k)" : "raw", o.gail_iterations,
      x.baseline_rollouts, o.seed, o.readings.label());
}

// Table 2's claims judged by docs/statistics.md: the verdict with its
// binding comparison's interval, then the numbers compared on the mean and
// on how many seeds' own tables the comparison comes out the claim's way
std::string verdict_lines(const std::vector<ClaimVerdict>& verdicts, const std::vector<Claim>& mean,
                          const std::vector<std::vector<Claim>>& seeds) {
  std::string s;
  for (std::size_t c = 0; c < verdicts.size(); ++c) {
    const ClaimVerdict& v = verdicts[c];
    int held = 0;
    for (const auto& seed : seeds) held += seed[c].holds ? 1 : 0;
    s += fmt::format("- {}: **{}** (against {}: {:+.3f}, 90% interval [{:+.3f}, {:+.3f}], {} seeds; docs/statistics.md). "
                     "Means: {}; the seeds' own tables: {} of {}.\n",
                     v.text, to_string(v.verdict), v.competitor, v.estimate, v.ci_low, v.ci_high, v.seeds, mean[c].text, held,
                     seeds.size());
  }
  return s;
}

// the lines on the baselines: descriptive, compared on the mean (no test)
std::string descriptive_lines(const std::vector<Claim>& lines) {
  std::string s;
  for (const Claim& c : lines) s += fmt::format("- {} (on the mean, not tested): {}.\n", c.text, c.holds ? "yes" : "no");
  return s;
}

// config.json: the options as given, the seeds, the data files read, the
// budgets in force, every learner's resolved inputs (those of the first
// seed: the others differ in their seeds alone) and what the cache did
nlohmann::json policy_config(const PolicyExperiment& x, const PolicyExperimentOptions& given,
                             const PolicyExperimentOptions& resolved, const SeedPlan& first,
                             const PolicyExperimentReport::Units& units) {
  nlohmann::json c = run_config("reproduce " + x.table_stem, nlohmann::json(given));
  std::vector<std::uint64_t> seeds;
  for (int i = 0; i < given.seeds; ++i) seeds.push_back(given.seed + static_cast<std::uint64_t>(i));
  c["seeds"] = seeds;
  std::vector<std::string> files = x.demos.files;
  files.insert(files.end(), x.withheld.files.begin(), x.withheld.files.end());
  if (runs_noisy_set(x, resolved)) files.insert(files.end(), x.noisy->files.begin(), x.noisy->files.end());
  c["data"] = data_files(files);
  c["budgets"] = {{"iterations", resolved.iterations},       {"alpha_iterations", resolved.alpha_iterations},
                  {"gail_iterations", resolved.gail_iterations}, {"eval_rollouts", resolved.eval_rollouts},
                  {"num_weights", resolved.num_weights}};
  nlohmann::json learners = nlohmann::json::object();
  for (const LearnerSpec* l : learners_of_run(x, resolved)) learners[l->name] = learner_inputs(x, resolved, first, *l);
  c["learners"] = {{"seed", first.seed}, {"inputs", learners}};
  c["cache"] = {{"dir", given.cache_dir},
                {"reuse_units_across_builds", given.reuse_units_across_builds},
                {"units", {{"computed", units.computed}, {"reused", units.reused}, {"reused_other_build", units.reused_other_build}}}};
  return c;
}

}  // namespace

PolicyExperimentReport compute_policy_experiment(const PolicyExperiment& x, const PolicyExperimentOptions& in,
                                                 const SeedDone& on_seed) {
  PolicyExperimentOptions o = in;
  o.validate();
  if (!x.env || !x.share || x.demos.trajectories.empty() || x.withheld.trajectories.empty())
    throw InvalidArgument("PolicyExperiment: needs an environment, training and withheld demonstrations and a share function");
  validate_learners(x.learners);
  if (o.quick) {
    o.iterations = o.alpha_iterations = x.quick.iterations;
    o.gail_iterations = x.quick.gail_iterations;
    o.eval_rollouts = x.quick.eval_rollouts;
    o.num_weights = x.quick.num_weights;
  }
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> features = x.env->feature_names();
  PolicyExperimentReport rep;
  // The seeds' work on psd's work queue, across MPI ranks when there are
  // several (policy_units.hpp): behaviour cloning per seed, then every seed x
  // learner; the root assembles each seed and hands it to on_seed.
  const auto comm = distributed::Communicator::world();
  const auto seeds_n = static_cast<std::size_t>(o.seeds);
  std::vector<SeedPlan> plans(seeds_n);
  for (std::size_t i = 0; i < seeds_n; ++i) {
    plans[i].seed = o.seed + static_cast<std::uint64_t>(i);
    // seed 0's files at the top of out_dir (as a one-seed run), the others in seed_<seed>/
    plans[i].dir = i == 0 ? o.out_dir : fmt::format("{}/seed_{}", o.out_dir, plans[i].seed);
    plans[i].label = o.seeds > 1 ? fmt::format("seed {}: ", plans[i].seed) : "";
    plans[i].figures = i == 0;
  }
  const UnitCache cache{o.cache_dir, o.code_fingerprint.empty() ? build_fingerprint() : o.code_fingerprint,
                        o.reuse_units_across_builds};
  UnitCacheCounts counts;
  // phase 1: behaviour cloning (and on the noisy set), then every rank gets every policy
  const std::size_t per_seed_bc = runs_noisy_set(x, o) ? 2 : 1;
  std::vector<std::string> bc_json(seeds_n * per_seed_bc);
  distributed::run_work_queue(
      comm, bc_json.size(), o.jobs,
      [&](std::size_t u) {
        const SeedPlan& plan = plans[u / per_seed_bc];
        const bool noisy = u % per_seed_bc == 1;
        return cached_unit(cache, bc_unit_key(x, o, plan, noisy), [&] { return behavior_cloning_unit(x, o, plan, noisy); },
                           &counts);
      },
      [&](std::size_t u, std::string&& json) { bc_json[u] = std::move(json); });
  {
    std::string bundle;
    if (comm.is_root()) {
      const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(nlohmann::json(bc_json));
      bundle.assign(bytes.begin(), bytes.end());
    }
    comm.broadcast(bundle);
    bc_json = nlohmann::json::from_cbor(bundle).get<std::vector<std::string>>();
  }
  std::vector<SeedStart> starts;
  for (std::size_t i = 0; i < seeds_n; ++i) {
    SeedStart seed_start{algo::GaussianMlp::from_json(bc_json[i * per_seed_bc]), std::nullopt};
    if (per_seed_bc == 2) seed_start.bc_noisy = algo::GaussianMlp::from_json(bc_json[i * per_seed_bc + 1]);
    starts.push_back(std::move(seed_start));
  }
  // phase 2: every seed x learner; a seed is assembled and handed to on_seed as soon as its last learner is in
  const std::size_t learners = learners_of_run(x, o).size();
  // queue position q -> unit (seed i, learner l): each learner for every seed, the longest learners first
  std::vector<std::pair<std::size_t, const LearnerSpec*>> unit_of;
  for (const LearnerSpec* l : learners_longest_first(x, o))
    for (std::size_t i = 0; i < seeds_n; ++i) unit_of.emplace_back(i, l);
  std::vector<std::map<std::string, LearnerResult>> results(seeds_n);
  std::vector<std::size_t> missing(seeds_n, learners);
  std::vector<SeedRun> seeds(seeds_n);
  std::vector<SeedOutputs> outputs(seeds_n);
  int units_done = 0;
  distributed::run_work_queue(
      comm, unit_of.size(), o.jobs,
      [&](std::size_t q) {
        // (not a structured binding: clang 14, the fuzz build's compiler, cannot capture one)
        const std::size_t i = unit_of[q].first;
        const LearnerSpec& learner = *unit_of[q].second;
        return cached_unit(cache, unit_key(x, o, plans[i], learner),
                           [&] { return encode(learner_unit(x, o, plans[i], starts[i], learner)); }, &counts);
      },
      [&](std::size_t q, std::string&& bytes) {
        const auto [i, learner] = unit_of[q];
        results[i][learner->name] = decode_learner_result(bytes);
        if (o.on_progress && comm.size() > 1)
          o.on_progress("learners done", ++units_done, static_cast<int>(unit_of.size()), "");
        if (--missing[i] > 0) return;
        seeds[i] = assemble_seed(x, o, plans[i], std::move(results[i]));
        outputs[i] = SeedOutputs{plans[i].seed, plans[i].dir, std::move(seeds[i].files), seeds[i].table};
        if (on_seed) on_seed(outputs[i]);
      });
  {  // what the cache did, summed over the ranks
    std::vector<double> c{double(counts.computed), double(counts.reused), double(counts.reused_other_build)};
    comm.allreduce_sum(c.data(), c.size());
    rep.units = {static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2])};
  }
  if (!comm.is_root()) return rep;  // the other ranks only ran units
  for (std::size_t i = 0; i < seeds_n; ++i) rep.per_seed.push_back(seeds[i].table);
  rep.seed_outputs = std::move(outputs);
  rep.table = mean_over_seeds(rep.per_seed);
  rep.figure_rollouts = std::move(seeds.front().rollouts);
  rep.training_curves = std::move(seeds.front().curves);

  // summary: what holds, on the mean and per seed
  std::string sum = "# " + x.title + " (Section 4.3): what holds here\n\n" + training_summary(x, o);
  sum += table_markdown(rep.table, features, x.share_label) + "\n";
  // Table 2's claims (table2_claims), then the lines on the baselines
  const FeatureScale theta_features = o.readings.settings(o, x.readings_scope).evaluation.theta_features;
  rep.claims = table2_claims(rep.table, theta_features, x.share_name);
  for (const auto& t : rep.per_seed) rep.claims_per_seed.push_back(table2_claims(t, theta_features, x.share_name));
  rep.verdicts = table2_verdicts(rep.per_seed, theta_features, x.share_name);
  sum += verdict_lines(rep.verdicts, rep.claims, rep.claims_per_seed);
  sum += descriptive_lines(baseline_claims(rep.table, x.share_name));
  if (runs_noisy_set(x, o)) {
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
  rep.config = policy_config(x, in, o, plans.front(), rep.units);
  return rep;
}

std::vector<std::string> write_seed_outputs(const PolicyExperiment& x, const PolicyExperimentOptions& o, const SeedOutputs& seed) {
  std::vector<std::string> files;
  std::filesystem::create_directories(seed.dir);
  for (const TextFile& f : seed.files) {
    write_file_atomic(seed.dir + "/" + f.name, f.text);
    files.push_back(seed.dir + "/" + f.name);
  }
  if (o.seeds > 1) {
    const std::string path = fmt::format("{}/table2_{}_seed_{}.csv", o.out_dir, x.table_stem, seed.seed);
    write_file_atomic(path, table_csv(seed.table, x.env->feature_names(), x.share_column, o.readings.label()));
    files.push_back(path);
  }
  return files;
}

std::vector<std::string> write_policy_experiment(const PolicyExperiment& x, const PolicyExperimentOptions& o,
                                                 const PolicyExperimentReport& rep) {
  std::vector<std::string> files;
  if (rep.table.empty()) return files;  // another rank's report
  const std::vector<std::string> features = x.env->feature_names();
  std::filesystem::create_directories(o.out_dir);
  auto write = [&](const std::string& name, const std::string& text) {
    write_file_atomic(o.out_dir + "/" + name, text);
    files.push_back(o.out_dir + "/" + name);
  };
  write("table2_" + x.table_stem + ".csv", table_csv(rep.table, features, x.share_column, o.readings.label()));
  write("table2_" + x.table_stem + ".md", table_markdown(rep.table, features, x.share_label));
  if (x.figures)
    for (auto& f : x.figures(o.out_dir, rep.figure_rollouts)) files.push_back(std::move(f));
  const std::vector<plot::Panel>& curves = rep.training_curves;
  const int columns = std::min<int>(3, static_cast<int>(curves.size()));
  const int rows = (static_cast<int>(curves.size()) + columns - 1) / columns;
  plot::save_figure(o.out_dir + "/training_curves", curves, columns, 600 * columns, 450 * rows);
  for (const char* ext : {".png", ".svg"}) files.push_back(o.out_dir + "/training_curves" + ext);
  write("claims.csv", verdicts_csv(rep.verdicts));
  write("summary.md", rep.summary);
  write("config.json", rep.config.dump(2) + "\n");
  return files;
}

PolicyExperimentReport run_policy_experiment(const PolicyExperiment& x, const PolicyExperimentOptions& o) {
  std::map<std::uint64_t, std::vector<std::string>> written;  // by seed: seeds finish in any order
  PolicyExperimentReport rep =
      compute_policy_experiment(x, o, [&](const SeedOutputs& seed) { written[seed.seed] = write_seed_outputs(x, o, seed); });
  if (rep.table.empty()) return rep;  // another rank's report
  for (auto& [seed, files] : written) rep.files.insert(rep.files.end(), files.begin(), files.end());
  for (auto& f : write_policy_experiment(x, o, rep)) rep.files.push_back(std::move(f));
  return rep;
}

}  // namespace psd::experiments
