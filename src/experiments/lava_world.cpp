// `psd reproduce lava-world`: 100 random 12 + 12 splits of the 24 Lava World
// demonstrations; PSD (eq. 9) against the demonstrations themselves, MaxEnt
// IRL, LPAL and BROIL; Table 1 and Figures 4-6.
#include "psd/experiments/lava_world.hpp"

#include "psd/experiments/run_config.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "lava_world_figures.hpp"
#include "psd/core/file.hpp"
#include "psd/core/distributed.hpp"
#include "psd/core/parallel.hpp"
#include "psd/dominance/certificate.hpp"
#include "psd/io/eigen_json.hpp"
#include "psd/algo/broil.hpp"
#include "psd/algo/fully_realizable_psd.hpp"
#include "psd/algo/lpal.hpp"
#include "psd/algo/maxent_irl.hpp"
#include "psd/core/error.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/dominance/stochastic.hpp"
#include "psd/dominance/match.hpp"
#include "psd/experiments/lava_world_data.hpp"
#include "psd/io/csv.hpp"

namespace psd::experiments {

void LavaWorldOptions::validate() const {
  if (splits < 1) throw InvalidArgument("LavaWorldOptions.splits must be >= 1");
  if (num_weights < 1) throw InvalidArgument("LavaWorldOptions.num_weights must be >= 1");
  if (jobs < 0) throw InvalidArgument("LavaWorldOptions.jobs must be >= 0");
  algo::BroilOptions{broil_lambda, broil_alpha}.validate();
}

namespace {

const std::vector<std::string> kMethods{"Demonstrations", "MaxEnt IRL", "LPAL", "BROIL", "PSD"};
// a method's place in kMethods (and in fit_all's result)
std::size_t method_index(const std::string& name) {
  const auto it = std::find(kMethods.begin(), kMethods.end(), name);
  PSD_ASSERT(it != kMethods.end(), "lava world: no method " + name);
  return static_cast<std::size_t>(it - kMethods.begin());
}
// Table 1 of the paper (min, avg, max), typed in from the paper for comparison
const double kPaperTable1[5][3] = {{0.08, 0.16, 0.50}, {0.00, 0.33, 1.00}, {0.00, 0.46, 1.00}, {0.00, 0.15, 1.00},
                                   {0.08, 0.47, 0.92}};
constexpr int kTrainHalf = 12;
constexpr int kMinTrain = 2;

struct SplitResult {
  std::vector<std::vector<double>> rate;  // strict stochastic-dominance rate [method][train size - kMinTrain]
  std::vector<double> weak_rate;          // [method], full training half
  std::vector<dominance::ParetoDominance> pareto;  // [method], full training half
  std::vector<double> matched;                     // [method]
};

}  // namespace
}  // namespace psd::experiments

// a split's result crosses ranks as CBOR (every double kept bit for bit)
namespace psd::dominance {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ParetoDominance, per_demo, min, avg, max)
}  // namespace psd::dominance

namespace psd::experiments {
namespace {
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(SplitResult, rate, weak_rate, pareto, matched)

struct Context {
  env::GridWorld world;
  std::vector<env::FeatureClass> classes;
  LavaWorldData data;
  Matrix thetas;
  algo::BayesianIrlOptions mcmc;
  algo::BroilOptions broil;
};

std::vector<int> split_order(std::uint64_t seed, int split, int n) {
  Rng rng = Rng::child(seed, static_cast<std::uint64_t>(split));
  std::vector<int> idx(n);
  for (int i = 0; i < n; ++i) idx[i] = i;
  for (int i = n - 1; i > 0; --i) std::swap(idx[i], idx[rng.uniform_int(static_cast<std::uint64_t>(i) + 1)]);
  return idx;
}

// The five imitators fitted on `train` (their order is kMethods').
std::vector<SampleSet> fit_all(const Context& c, const SampleSet& train, std::uint64_t mcmc_seed,
                               algo::FullyRealizableResult* psd_out = nullptr) {
  std::vector<SampleSet> out;
  out.push_back(train);
  out.push_back(algo::fit_maxent_irl(c.classes, train).imitator);
  out.push_back(algo::fit_lpal(c.world, train).imitator.trajectories);
  algo::BayesianIrlOptions mcmc = c.mcmc;
  mcmc.seed = mcmc_seed;
  const Matrix posterior = algo::sample_reward_posterior(c.world, train.ids(), mcmc);
  out.push_back(algo::fit_broil(c.world, posterior, train, c.broil).imitator.trajectories);
  algo::FullyRealizableResult psd = algo::fit_fully_realizable(c.data.candidates, train, Sense::kCost);
  out.push_back(psd.imitator);
  if (psd_out) *psd_out = std::move(psd);
  return out;
}

// the seed of the learners fitted on the first n training demonstrations of `split`
std::uint64_t fit_seed(std::uint64_t seed, int split, int n) {
  return Rng::child(seed, 1000003ULL * static_cast<std::uint64_t>(split + 1) + static_cast<std::uint64_t>(n)).next_u64();
}

SplitResult run_split(const Context& c, std::uint64_t seed, int split) {
  const std::vector<int> order = split_order(seed, split, c.data.demos.size());
  const SampleSet test = c.data.demos.subset({order.begin() + kTrainHalf, order.end()});
  SplitResult r;
  r.rate.assign(kMethods.size(), std::vector<double>(kTrainHalf - kMinTrain + 1));
  for (int n = kMinTrain; n <= kTrainHalf; ++n) {
    const SampleSet train = c.data.demos.subset({order.begin(), order.begin() + n});
    const auto imitators = fit_all(c, train, fit_seed(seed, split, n));
    for (std::size_t m = 0; m < kMethods.size(); ++m) {
      const auto d = dominance::dominance_rate(imitators[m], test, c.thetas, Sense::kCost, 1);
      r.rate[m][n - kMinTrain] = d.strict_rate;
      if (n == kTrainHalf) {
        r.weak_rate.push_back(d.rate);
        r.pareto.push_back(dominance::pareto_dominance(imitators[m], test, Sense::kCost));
        r.matched.push_back(dominance::match(imitators[m], test, {}).value);  // exact, alpha ones, no margin, cost sense
      }
    }
  }
  return r;
}

std::string table_markdown(const std::vector<MethodRow>& rows) {
  std::string md =
      "| Policy | min | avg | max | strict dominance rate | weak | eq. (8) value | certified splits | paper min | paper avg | paper max |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    md += fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n", r.method,
                      r.pareto_min, r.pareto_avg, r.pareto_max, r.strict_rate, r.weak_rate, r.matched_subdominance,
                      r.certified_fraction, r.paper_min, r.paper_avg, r.paper_max);
  return md;
}

std::string summary_text(const LavaWorldReport& rep, const LavaWorldOptions& o) {
  const auto& t = rep.table;
  const MethodRow& psd = t.back();
  bool min_only_psd = psd.pareto_min > 0, avg_best = true, rate_best_everywhere = true;
  std::string min_others, avg_others, rate_losses;
  for (std::size_t m = 1; m + 1 < t.size(); ++m) {
    if (t[m].pareto_min > 0) {
      min_only_psd = false;
      min_others += fmt::format(" {} {:.4g};", t[m].method, t[m].pareto_min);
    }
    if (t[m].pareto_avg >= psd.pareto_avg) {
      avg_best = false;
      avg_others += fmt::format(" {} {:.3f};", t[m].method, t[m].pareto_avg);
    }
  }
  const std::size_t p = t.size() - 1;
  for (std::size_t s = 0; s < rep.train_sizes.size(); ++s)
    for (std::size_t m = 0; m < p; ++m)
      if (rep.rate_mean[m][s] >= rep.rate_mean[p][s]) {
        rate_best_everywhere = false;
        rate_losses += fmt::format(" n={} {} {:.3f} vs PSD {:.3f};", rep.train_sizes[s], t[m].method,
                                   rep.rate_mean[m][s], rep.rate_mean[p][s]);
      }
  std::string s = "# Lava World (Section 4.2): what holds here\n\n";
  s += fmt::format("{} splits, {} random reward weights, seed {}{}.\n\n", o.quick ? 3 : o.splits,
                   o.quick ? 200 : o.num_weights, o.seed, o.quick ? " (--quick)" : "");
  s += table_markdown(t) + "\n";
  s += fmt::format("- PSD's minimum Pareto dominance is above zero: {} (mean of per-split minima {:.3f}; paper 0.08).\n",
                   psd.pareto_min > 0 ? "holds" : "does not hold", psd.pareto_min);
  s += fmt::format("- The other learners' minimum is zero: {}.{}\n", min_only_psd ? "holds" : "does not hold",
                   min_only_psd ? "" : " Above zero here:" + min_others);
  s += fmt::format("- PSD's average Pareto dominance is the highest: {} (PSD {:.3f}).{}\n",
                   avg_best ? "holds" : "does not hold", psd.pareto_avg, avg_best ? "" : " At least as high:" + avg_others);
  s += fmt::format("- PSD's (strict) dominance rate is the highest at every training size (Figure 6): {}.{}\n",
                   rate_best_everywhere ? "holds" : "does not hold",
                   rate_best_everywhere ? "" : " Exceptions:" + rate_losses);
  s += "\nOur layout differs from the paper's (docs/lava_world.md), so the numbers differ; the paper's values are "
       "typed in from its Table 1 for comparison, not measured.\n";
  return s;
}

}  // namespace

LavaWorldReport compute_lava_world(const LavaWorldOptions& options_in) {
  LavaWorldOptions o = options_in;
  o.validate();
  if (o.quick) {
    o.splits = 3;
    o.num_weights = 200;
  }
  const auto start = std::chrono::steady_clock::now();
  const env::GridWorld world = env::lava_world();
  auto load = [&]() -> LavaWorldData {
    if (o.data_dir.empty()) return make_lava_world_data(world);
    LavaWorldData d{io::read_sample_set_csv(o.data_dir + "/candidates.csv"),
                    io::read_sample_set_csv(o.data_dir + "/demos.csv")};
    if (d.demos.ids().empty()) throw InvalidArgument(o.data_dir + "/demos.csv: needs the id column (action sequences)");
    // each demonstration's id must be an action sequence with its features
    for (int i = 0; i < d.demos.size(); ++i)
      if (world.features_of(d.demos.ids()[i]) != d.demos.features().row(i).transpose())
        throw InvalidArgument(o.data_dir + "/demos.csv: row " + std::to_string(i + 1) +
                              ": features differ from those of path " + d.demos.ids()[i]);
    return d;
  };
  Rng weight_rng(o.seed);
  algo::BayesianIrlOptions mcmc;
  if (o.quick) {
    mcmc.num_steps = 600;
    mcmc.burn_in = 100;
  }
  const Context c{world, env::enumerate_goal_features(world), load(),
                  dominance::random_simplex_weights(o.num_weights, 2, weight_rng), mcmc,
                  algo::BroilOptions{o.broil_lambda, o.broil_alpha}};

  // splits from the work queue (across MPI ranks when there are several);
  // each result lands in its own slot, on the root
  const auto comm = distributed::Communicator::world();
  std::vector<SplitResult> results(o.splits);
  int done = 0;
  distributed::run_work_queue(
      comm, static_cast<std::size_t>(o.splits), o.jobs,
      [&](std::size_t s) {
        const nlohmann::json j = run_split(c, o.seed, static_cast<int>(s));
        const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(j);
        return std::string(bytes.begin(), bytes.end());
      },
      [&](std::size_t s, std::string&& bytes) {
        results[s] = nlohmann::json::from_cbor(bytes).get<SplitResult>();
        if (o.on_progress) o.on_progress(++done, o.splits);
      });
  LavaWorldReport rep;
  if (!comm.is_root()) return rep;  // the other ranks only computed splits

  // aggregate
  const std::size_t nm = kMethods.size();
  const int nsizes = kTrainHalf - kMinTrain + 1;
  for (int n = kMinTrain; n <= kTrainHalf; ++n) rep.train_sizes.push_back(n);
  rep.rate_mean.assign(nm, std::vector<double>(nsizes, 0.0));
  rep.rate_stderr.assign(nm, std::vector<double>(nsizes, 0.0));
  const double ns = o.splits;
  for (std::size_t m = 0; m < nm; ++m) {
    MethodRow row{kMethods[m]};
    row.paper_min = kPaperTable1[m][0];
    row.paper_avg = kPaperTable1[m][1];
    row.paper_max = kPaperTable1[m][2];
    for (const auto& r : results) {
      row.pareto_min += r.pareto[m].min / ns;
      row.pareto_avg += r.pareto[m].avg / ns;
      row.pareto_max += r.pareto[m].max / ns;
      row.strict_rate += r.rate[m].back() / ns;
      row.weak_rate += r.weak_rate[m] / ns;
      row.matched_subdominance += r.matched[m] / ns;
      row.certified_fraction += (r.matched[m] <= dominance::kCertifiedMatchedValue ? 1.0 : 0.0) / ns;
    }
    rep.table.push_back(row);
    for (int s = 0; s < nsizes; ++s) {
      double mean = 0, sq = 0;
      for (const auto& r : results) mean += r.rate[m][s] / ns;
      for (const auto& r : results) sq += (r.rate[m][s] - mean) * (r.rate[m][s] - mean);
      rep.rate_mean[m][s] = mean;
      rep.rate_stderr[m][s] = o.splits > 1 ? std::sqrt(sq / (ns - 1) / ns) : 0.0;
    }
  }
  for (int s = 0; s < o.splits; ++s)
    for (std::size_t m = 0; m < nm; ++m) {
      const SplitResult& r = results[s];
      rep.splits.push_back({s, kMethods[m], r.pareto[m].min, r.pareto[m].avg, r.pareto[m].max, r.rate[m].back(), r.weak_rate[m],
                            r.matched[m]});
    }

  // what the figures draw: split 0
  {
    const std::vector<int> order = split_order(o.seed, 0, c.data.demos.size());
    LavaWorldFigureData f{c.world, c.data.demos.subset({order.begin(), order.begin() + kTrainHalf}),
                          c.data.demos.subset({order.begin() + kTrainHalf, order.end()}),
                          algo::FullyRealizableResult{c.data.candidates, {}, {}, 0, 0, false}, Matrix(), {}, {}};
    const auto imitators = fit_all(c, f.train, fit_seed(o.seed, 0, kTrainHalf), &f.psd);
    f.test_plan = dominance::match(f.psd.imitator, f.test, {}).plan.dense();
    f.curves = {f.test, imitators[method_index("PSD")], imitators[method_index("MaxEnt IRL")], imitators[method_index("BROIL")]};
    f.curve_names = {"demos (test)", "PSD", "MaxEnt IRL", "BROIL (Regret)"};
    rep.figure_data = std::move(f);
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string workers = comm.size() > 1 ? fmt::format("{} MPI ranks of {} worker threads each", comm.size(), resolve_jobs(o.jobs))
                                              : fmt::format("{} worker threads", std::min(resolve_jobs(o.jobs), o.splits));
  rep.summary = summary_text(rep, o) + fmt::format("\nRun time: {:.1f} s with {}.\n", rep.seconds, workers);
  return rep;
}

std::vector<std::string> write_lava_world(const LavaWorldReport& rep, const std::string& out_dir) {
  std::vector<std::string> files;
  if (rep.table.empty()) return files;  // another rank's report
  PSD_ASSERT(rep.figure_data.has_value(), "write_lava_world: the report has no figure data");
  std::filesystem::create_directories(out_dir);
  auto write = [&](const std::string& name, const std::string& text) {
    write_file_atomic(out_dir + "/" + name, text);
    files.push_back(out_dir + "/" + name);
  };
  const int splits = rep.splits.empty() ? 0 : rep.splits.back().split + 1;
  std::ostringstream t1, f6, sp;
  t1 << "method,pareto_min,pareto_avg,pareto_max,strict_rate,weak_rate,matched_subdominance,certified_fraction,"
        "paper_pareto_min,paper_pareto_avg,paper_pareto_max\n";
  for (const auto& r : rep.table)
    t1 << fmt::format("{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.4f},{:.2f},{:.2f},{:.2f}\n", r.method, r.pareto_min,
                      r.pareto_avg, r.pareto_max, r.strict_rate, r.weak_rate, r.matched_subdominance, r.certified_fraction,
                      r.paper_min, r.paper_avg, r.paper_max);
  f6 << "method,n_train,strict_rate_mean,strict_rate_stderr,splits\n";
  for (std::size_t m = 0; m < rep.table.size(); ++m)
    for (std::size_t s = 0; s < rep.train_sizes.size(); ++s)
      f6 << fmt::format("{},{},{:.6f},{:.6f},{}\n", rep.table[m].method, rep.train_sizes[s], rep.rate_mean[m][s],
                        rep.rate_stderr[m][s], splits);
  sp << "split,method,pareto_min,pareto_avg,pareto_max,strict_rate,weak_rate,matched_subdominance\n";
  for (const SplitRow& r : rep.splits)
    sp << fmt::format("{},{},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}\n", r.split, r.method, r.pareto_min, r.pareto_avg,
                      r.pareto_max, r.strict_rate, r.weak_rate, r.matched_subdominance);
  write("table1.csv", t1.str());
  write("table1.md", table_markdown(rep.table));
  write("figure6.csv", f6.str());
  write("splits.csv", sp.str());
  const LavaWorldFigureData& f = *rep.figure_data;
  std::vector<std::string> methods;
  for (const MethodRow& r : rep.table) methods.push_back(r.method);
  for (auto& path : write_lava_world_figures(out_dir, f.world, f.train, f.test, f.psd, f.test_plan, f.curves, f.curve_names,
                                             methods, rep.train_sizes, rep.rate_mean, rep.rate_stderr))
    files.push_back(std::move(path));
  write("summary.md", rep.summary);
  return files;
}

LavaWorldReport run_lava_world(const LavaWorldOptions& options) {
  LavaWorldReport rep = compute_lava_world(options);
  rep.files = write_lava_world(rep, options.out_dir);
  if (!rep.files.empty()) {  // the root: config.json beside the tables
    nlohmann::json c = run_config("reproduce lava-world", nlohmann::json(options));
    c["data"] = options.data_dir.empty() ? nlohmann::json::array()
                                         : nlohmann::json(data_files({path_in(options.data_dir, "candidates.csv"),
                                                                      path_in(options.data_dir, "demos.csv")}));
    const std::string path = path_in(options.out_dir, "config.json");
    write_file_atomic(path, c.dump(2) + "\n");
    rep.files.push_back(path);
  }
  return rep;
}

}  // namespace psd::experiments
