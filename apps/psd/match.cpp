// psd match: the matched subdominance transport of eq. (8), through
// dominance::match (the same call as psd.match).
#include <fmt/format.h>

#include <iostream>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "psd/core/file.hpp"
#include "psd/dominance/match.hpp"
#include "psd/io/csv.hpp"
#include "psd/io/plan.hpp"

namespace psd::cli {

Runner add_match(CLI::App& app) {
  struct Args {
    std::string demos, imitator, sense = "cost", alpha, solver = "exact", out;
    double margin = 0;
    std::optional<double> reg;
    io::PlanFileOptions file;
  };
  auto args = std::make_shared<Args>();
  app.add_option("--demos", args->demos, "Demonstrations CSV")->required();
  app.add_option("--imitator", args->imitator, "Imitator samples CSV (same feature columns)")->required();
  app.add_option("--sense", args->sense, "cost (lower is better) or reward")->capture_default_str();
  app.add_option("--alpha", args->alpha, "Subdominance weights alpha_k > 0 of eq. (7), comma-separated (default ones)");
  app.add_option("--margin", args->margin, "Subdominance margin beta >= 0 of eq. (7)")->capture_default_str();
  app.add_option("--solver", args->solver,
                 "exact: network simplex (eq. 8); sinkhorn: entropic OT with epsilon = --reg; "
                 "quadratic: min <gamma,C> + reg ||gamma||^2 (the paper's MOSEK lambda)")
      ->check(library_check("SOLVER", [](const std::string& t) { dominance::parse_match_solver(t); }))
      ->capture_default_str();
  app.add_option("--reg", args->reg, "Regularisation of sinkhorn (epsilon, default 0.01) or quadratic (lambda, default 0.001)");
  app.add_option("--out", args->out,
                 "The plan: plan.csv (rows i,j,mass, 0-based) or plan.npy (numpy: rows i, j, mass, or N x M with --dense)")
      ->required();
  app.add_option("--threshold", args->file.threshold,
                 "Regularised plans: drop entries below this fraction of the total mass (default 1e-12; the dropped mass is "
                 "reported)");
  app.add_flag("--dense", args->file.dense, "With --out plan.npy: the whole N x M array");
  return [args]() {
    dominance::MatchOptions o;
    o.solver = dominance::parse_match_solver(args->solver);
    o.reg = args->reg;
    o.sense = parse_sense(args->sense);
    o.margin = args->margin;
    args->file.validate(args->out, o.solver);  // the output's options too, before any work
    const SamplePair data = io::read_sample_pair(args->demos, args->imitator);
    o.alpha = parse_alpha(args->alpha, data.demos.num_features());
    const dominance::MatchResult r = dominance::match(data.imitator, data.demos, o);
    const io::PlanFileReport written = io::write_plan(args->out, r, args->file);
    const std::string solver = dominance::to_string(o.solver);
    std::cout << fmt::format("matched subdominance ({}): {:.10g}\n", solver, r.value);
    if (o.solver == dominance::MatchSolver::kExact) {
      std::cout << fmt::format("status: {}  plan entries: {}  iterations: {}\n", ot::to_string(r.status), written.entries,
                               r.iterations);
    } else {
      std::cout << fmt::format("regularised objective: {:.10g}\n", r.objective);
      std::cout << fmt::format("status: {}  marginal error: {:.2e}  iterations: {}\n", ot::to_string(r.status), r.marginal_error,
                               r.iterations);
      std::cout << fmt::format("plan entries written: {}  mass below the threshold, not written: {:.3g}\n", written.entries,
                               written.dropped_mass);
    }
    if (r.status != ot::Status::kOptimal) std::cerr << "psd: warning: " << r.message << "\n";
    return 0;
  };
}

}  // namespace psd::cli
