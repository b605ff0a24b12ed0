// psd evaluate: the evaluation metrics of Section 4.1 plus the certificates
// of Section 3 for one imitator sample set against demonstrations.
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "progress.hpp"
#include "psd/dominance/evaluation.hpp"
#include "psd/core/file.hpp"
#include "psd/io/csv.hpp"
#include "psd/io/json.hpp"

namespace psd::cli {

namespace {

struct EvaluateArgs {
  std::string demos, imitator, sense = "cost", weights, alpha, levels = "0.1,0.25,0.5,0.75,0.9", json;
  int random_weights = 1000;
  std::uint64_t seed = 0;
  double margin = 0;
  long pss_budget = dominance::PssOptions{}.max_nodes;
  int jobs = 0;
};

void print_summary(std::ostream& out, const dominance::EvaluationReport& r) {
  std::string names;
  for (const auto& n : r.features) names += (names.empty() ? "" : ", ") + n;
  out << fmt::format("demonstrations: {}   imitator samples: {}   features ({}): {}\n", r.n_demos, r.n_imitator,
                     to_string(r.sense), names);
  out << fmt::format("Pareto dominance P(imitator no worse than demo j):  min {:.4f}  avg {:.4f}  max {:.4f}\n",
                     r.pareto.min, r.pareto.avg, r.pareto.max);
  out << fmt::format("stochastic dominance over {} weights (Def. 2.4):     rate {:.4f}  strict {:.4f}\n",
                     r.stochastic.num_weights, r.stochastic.rate, r.stochastic.strict_rate);
  out << fmt::format("matched subdominance, eq. (8), margin {}:          {:.6g}{}\n", r.margin,
                     r.matched_subdominance,
                     r.matched_subdominance == 0 ? "  (zero: PSD certified, Theorem 3.6)" : "");
  std::string theta;
  for (Eigen::Index k = 0; k < r.pss.theta.size(); ++k) theta += (k ? ", " : "") + fmt::format("{:.4g}", r.pss.theta[k]);
  out << fmt::format("pluralistic subdominance, Def. 3.2:  [{:.6g}, {:.6g}] {} at theta = ({})\n", r.pss.lower,
                     r.pss.upper, r.pss.exact ? "exact" : "bracket", theta);
  if (r.pss.exact && r.pss.upper <= 1e-12) out << "  zero: the imitator dominates for every conical reward (Theorem 3.3)\n";
  for (const auto& w : r.per_weight) {
    std::string t;
    for (Eigen::Index k = 0; k < w.theta.size(); ++k) t += (k ? ", " : "") + fmt::format("{:.4g}", w.theta[k]);
    out << fmt::format("  theta ({}): {}  mean reward imitator {:.4g} vs demos {:.4g}\n", t,
                       w.dominance.strict ? "strictly dominates" : w.dominance.weak ? "dominates" : "does not dominate",
                       w.imitator.mean, w.demos.mean);
  }
}

}  // namespace

Runner add_evaluate(CLI::App& app) {
  auto args = std::make_shared<EvaluateArgs>();
  app.add_option("--demos", args->demos, "Demonstrations CSV (features, optional weight/id/label columns)")->required();
  app.add_option("--imitator", args->imitator, "Imitator samples CSV with the same feature columns (any order)")
      ->required();
  app.add_option("--sense", args->sense, "cost: lower features are better (default); reward: higher are better")
      ->capture_default_str();
  auto* w = app.add_option("--weights", args->weights,
                           "CSV of reward weights theta >= 0 (one row each, same feature header); "
                           "adds per-weight VaR/CVaR/RVaR (Theorem 2.5)");
  app.add_option("--random-weights", args->random_weights,
                 "Number of weights drawn uniformly from the simplex (Dirichlet(1,...,1)) when --weights is absent")
      ->capture_default_str()
      ->excludes(w);
  app.add_option("--seed", args->seed, "Seed of the random weights and of the PSS search")->capture_default_str();
  app.add_option("--alpha", args->alpha, "Subdominance weights alpha_k > 0 of eq. (7)/(8), comma-separated (default 1,...,1)");
  app.add_option("--margin", args->margin, "Subdominance margin beta >= 0 of eq. (7)/(8)")->capture_default_str();
  app.add_option("--levels", args->levels, "Increasing levels in (0,1] for VaR/CVaR (Def. A.1-A.3); RVaR uses consecutive pairs")
      ->capture_default_str();
  app.add_option("--pss-budget", args->pss_budget,
                 "Branch-and-bound regions for the PSS bracket of Def. 3.2 when K >= 3 (each one sorted 1-D "
                 "coupling, O((N + M) log(N + M)); large ones also one exact OT); the bracket is valid at any budget")
      ->capture_default_str();
  app.add_option("--jobs", args->jobs, "Worker threads for the dominance rate (0: all cores); results do not depend on it")
      ->capture_default_str();
  add_deprecated_alias(app, "--threads", "--jobs", args->jobs);
  app.add_option("--json", args->json, "Also write the report as JSON to FILE, or to standard output with '-'");

  return [args]() {
    dominance::EvaluateOptions opt;
    opt.sense = parse_sense(args->sense);
    if (args->pss_budget < 1) throw UsageError("--pss-budget must be >= 1");
    opt.levels = parse_number_list(args->levels, "--levels");  // their range and order: EvaluateOptions::validate
    const SamplePair data = io::read_sample_pair(args->demos, args->imitator);
    const int k = data.demos.num_features();
    opt.alpha = parse_alpha(args->alpha, k);
    opt.margin = args->margin;
    opt.random_weights = args->random_weights;
    opt.seed = args->seed;
    opt.jobs = args->jobs;
    opt.pss.max_nodes = args->pss_budget;
    opt.pss.seed = args->seed;
    // the K >= 3 bracket can take a while on large sets: report progress on stderr after 2 s
    ProgressLine progress("PSS bracket (regions)", 2.0);
    const long budget = args->pss_budget;
    opt.pss.on_progress = [&progress, budget](long nodes, double lower, double upper) {
      progress.update(nodes, budget, fmt::format("[{:.6g}, {:.6g}]", lower, upper));
    };
    if (!args->weights.empty()) opt.weights = io::read_weights_csv(args->weights, data.demos.names());

    const auto report = dominance::evaluate(data.imitator, data.demos, opt);
    progress.finish();
    const std::string json = io::to_json(report).dump(2) + "\n";
    if (args->json == "-") {
      print_summary(std::cerr, report);
      std::cout << json;
    } else {
      print_summary(std::cout, report);
      if (!args->json.empty()) write_file_atomic(args->json, json);
    }
    return 0;
  };
}

}  // namespace psd::cli
