// psd fit: the fully realizable PSD imitator of Definition 3.7 / eq. (9).
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "psd/algo/fully_realizable_psd.hpp"
#include "psd/core/error.hpp"
#include "psd/io/csv.hpp"

namespace psd::cli {

Runner add_fit(CLI::App& app) {
  struct Args {
    std::string candidates, demos, sense = "cost", alpha, regularizer = "marginal", out;
    double margin = 0.5, lambda = 1e-3;
    bool no_prune = false;
  };
  auto args = std::make_shared<Args>();
  app.add_option("--candidates", args->candidates, "Candidate trajectories CSV (the imitator's possible support)")->required();
  app.add_option("--demos", args->demos, "Demonstrations CSV (their weights are the fixed marginal of eq. 9)")->required();
  app.add_option("--sense", args->sense, "cost (lower is better) or reward")->capture_default_str();
  app.add_option("--alpha", args->alpha, "Subdominance weights alpha_k > 0 of eq. (7), comma-separated (default ones)");
  app.add_option("--margin", args->margin, "Subdominance margin beta >= 0 of eq. (7) (Sec. 4.2: 0.5)")->capture_default_str();
  app.add_option("--reg", args->lambda, "Regularisation weight lambda > 0 of eq. (9) (Sec. 4.2: 0.001)")->capture_default_str();
  add_deprecated_alias(app, "--lambda", "--reg", args->lambda);
  app.add_option("--regularizer", args->regularizer,
                 "marginal: lambda ||P_pi||^2 on the imitator distribution (Sec. 4.2); plan: lambda ||gamma||^2")
      ->check(CLI::IsMember({"marginal", "plan"}))
      ->capture_default_str();
  app.add_flag("--no-prune", args->no_prune, "Keep candidates that another candidate Pareto-dominates");
  app.add_option("--out", args->out, "Imitator distribution CSV: the kept candidate rows with a weight column")->required();
  return [args]() {
    const Sense sense = parse_sense(args->sense);
    // the candidates play the imitator's role in read_sample_pair
    const SamplePair data = io::read_sample_pair(args->demos, args->candidates);
    algo::FullyRealizableOptions o;
    o.alpha = parse_alpha(args->alpha, data.demos.num_features());
    o.margin = args->margin;
    o.lambda = args->lambda;
    o.regularizer = ot::parse_one_sided_regularizer(args->regularizer);
    o.prune = !args->no_prune;
    const auto r = algo::fit_fully_realizable(data.imitator, data.demos, sense, o);
    io::write_sample_set_csv(args->out, r.imitator);
    std::cout << fmt::format("eq. (9) objective {:.10g}  (certified gap {:.2e}; {} of {} candidates kept after pruning)\n",
                             r.objective, r.optimality_gap, r.kept.size(), data.imitator.size());
    if (!r.converged) std::cerr << "psd: warning: the eq. (9) solver hit its iteration limit before the gap closed\n";
    std::cout << "wrote " << args->out << "\n";
    return 0;
  };
}

}  // namespace psd::cli
