// psd match: the matched subdominance transport of eq. (8).
#include <fmt/format.h>

#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "psd/dominance/subdominance.hpp"
#include "psd/core/file.hpp"
#include "psd/io/csv.hpp"
#include "psd/ot/quadratic.hpp"
#include "psd/ot/sinkhorn.hpp"

namespace psd::cli {

Runner add_match(CLI::App& app) {
  struct Args {
    std::string demos, imitator, sense = "cost", alpha, solver = "exact", out;
    double margin = 0;
    double reg = -1;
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
      ->check(CLI::IsMember({"exact", "sinkhorn", "quadratic"}))
      ->capture_default_str();
  app.add_option("--reg", args->reg, "Regularisation of sinkhorn (epsilon, default 0.01) or quadratic (lambda, default 0.001)");
  app.add_option("--out", args->out, "Write the plan as CSV rows i,j,mass (non-zero entries, 0-based indices)")->required();
  return [args]() {
    const Sense sense = parse_sense_option(args->sense);
    if (!(args->margin >= 0)) throw UsageError("--margin must be >= 0");
    const SamplePair data = read_sample_pair(args->demos, args->imitator);
    const Vector alpha = parse_alpha(args->alpha, data.demos.num_features());
    if (args->solver == "exact") {
      // arcs priced from the features, the plan kept sparse: no N x M storage
      const auto r = dominance::matched_subdominance_sparse(data.imitator, data.demos, alpha, args->margin, sense);
      std::ostringstream csv;
      csv << "i,j,mass\n";
      for (std::size_t e = 0; e < r.plan.mass.size(); ++e)
        csv << r.plan.rows[e] << "," << r.plan.cols[e] << "," << io::format_double(r.plan.mass[e]) << "\n";
      write_file_atomic(args->out, csv.str());
      std::cout << fmt::format("matched subdominance (exact): {:.10g}\n", r.value);
      std::cout << fmt::format("status: {}  plan entries: {}  iterations: {}\n", ot::to_string(r.status), r.plan.mass.size(),
                               r.iterations);
      if (r.status != ot::Status::kOptimal) std::cerr << "psd: warning: network simplex: pivot limit reached\n";
      return 0;
    }
    const Matrix cost = dominance::subdominance_matrix(data.imitator, data.demos, alpha, args->margin, sense);
    const Vector& a = data.imitator.weights();
    const Vector& b = data.demos.weights();
    ot::TransportResult r;
    if (args->solver == "sinkhorn") {
      ot::SinkhornOptions o;
      if (args->reg != -1) o.epsilon = args->reg;
      if (!(o.epsilon > 0)) throw UsageError("--reg must be > 0");
      r = ot::solve_sinkhorn(a, b, cost, o);
    } else {
      ot::QuadraticOptions o;
      if (args->reg != -1) o.lambda = args->reg;
      if (!(o.lambda > 0)) throw UsageError("--reg must be > 0");
      r = ot::solve_quadratic(a, b, cost, o);
    }
    std::ostringstream csv;
    csv << "i,j,mass\n";
    for (Eigen::Index i = 0; i < r.plan.rows(); ++i)
      for (Eigen::Index j = 0; j < r.plan.cols(); ++j)
        if (r.plan(i, j) > 0) csv << i << "," << j << "," << io::format_double(r.plan(i, j)) << "\n";
    write_file_atomic(args->out, csv.str());
    std::cout << fmt::format("matched subdominance ({}): {:.10g}\n", args->solver, r.value);
    if (args->solver != "exact") std::cout << fmt::format("regularised objective: {:.10g}\n", r.objective);
    std::cout << fmt::format("status: {}  marginal error: {:.2e}  iterations: {}\n", ot::to_string(r.status),
                             r.marginal_error, r.iterations);
    if (r.status != ot::Status::kOptimal) std::cerr << "psd: warning: " << r.message << "\n";
    return 0;
  };
}

}  // namespace psd::cli
