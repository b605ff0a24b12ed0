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

namespace psd::cli {

Runner add_match(CLI::App& app) {
  struct Args {
    std::string demos, imitator, sense = "cost", alpha, solver = "exact", out;
    double margin = 0;
    std::optional<double> reg;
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
  app.add_option("--out", args->out, "Write the plan as CSV rows i,j,mass (non-zero entries, 0-based indices)")->required();
  return [args]() {
    dominance::MatchOptions o;
    o.solver = dominance::parse_match_solver(args->solver);
    o.reg = args->reg;
    o.sense = parse_sense(args->sense);
    o.margin = args->margin;
    const SamplePair data = io::read_sample_pair(args->demos, args->imitator);
    o.alpha = parse_alpha(args->alpha, data.demos.num_features());
    const dominance::MatchResult r = dominance::match(data.imitator, data.demos, o);
    std::ostringstream csv;
    csv << "i,j,mass\n";
    if (o.solver == dominance::MatchSolver::kExact) {
      const dominance::SparsePlan& p = r.sparse_plan;
      for (std::size_t e = 0; e < p.mass.size(); ++e) csv << p.rows[e] << "," << p.cols[e] << "," << io::format_double(p.mass[e]) << "\n";
    } else {
      for (Eigen::Index i = 0; i < r.dense_plan.rows(); ++i)
        for (Eigen::Index j = 0; j < r.dense_plan.cols(); ++j)
          if (r.dense_plan(i, j) > 0) csv << i << "," << j << "," << io::format_double(r.dense_plan(i, j)) << "\n";
    }
    write_file_atomic(args->out, csv.str());
    const std::string solver = dominance::to_string(o.solver);
    std::cout << fmt::format("matched subdominance ({}): {:.10g}\n", solver, r.value);
    if (o.solver == dominance::MatchSolver::kExact) {
      std::cout << fmt::format("status: {}  plan entries: {}  iterations: {}\n", ot::to_string(r.status), r.sparse_plan.mass.size(),
                               r.iterations);
    } else {
      std::cout << fmt::format("regularised objective: {:.10g}\n", r.objective);
      std::cout << fmt::format("status: {}  marginal error: {:.2e}  iterations: {}\n", ot::to_string(r.status), r.marginal_error,
                               r.iterations);
    }
    if (r.status != ot::Status::kOptimal) std::cerr << "psd: warning: " << r.message << "\n";
    return 0;
  };
}

}  // namespace psd::cli
