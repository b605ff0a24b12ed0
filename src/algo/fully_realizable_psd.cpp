#include "psd/algo/fully_realizable_psd.hpp"

#include <fmt/format.h>

#include "psd/core/error.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/dominance/subdominance.hpp"

namespace psd::algo {

void FullyRealizableOptions::validate(int num_features) const {
  dominance::validate_alpha_beta(alpha.size() ? alpha : Vector::Ones(num_features), margin, num_features);
  if (!(lambda > 0)) throw InvalidArgument(fmt::format("lambda (reg) must be > 0, got {}", lambda));
  if (max_iterations < 1) throw InvalidArgument("FullyRealizableOptions.max_iterations must be >= 1");
  if (!(tolerance > 0)) throw InvalidArgument("FullyRealizableOptions.tolerance must be > 0");
}

FullyRealizableResult fit_fully_realizable(const SampleSet& candidates, const SampleSet& demos, Sense sense,
                                           const FullyRealizableOptions& options) {
  require_same_features(candidates, demos);
  options.validate(candidates.num_features());
  std::vector<int> kept;
  if (options.prune) {
    kept = dominance::pareto_front(candidates, sense);
  } else {
    for (int i = 0; i < candidates.size(); ++i) kept.push_back(i);
  }
  const SampleSet pool = candidates.subset(kept);
  const Vector alpha = options.alpha.size() ? options.alpha : Vector::Ones(candidates.num_features());
  const Matrix cost = dominance::subdominance_matrix(pool, demos, alpha, options.margin, sense);
  ot::OneSidedOptions solver;
  solver.lambda = options.lambda;
  solver.regularizer = options.regularizer;
  solver.max_iterations = options.max_iterations;
  solver.tolerance = options.tolerance;
  const ot::OneSidedResult r = ot::solve_one_sided(demos.weights(), cost, solver);
  FullyRealizableResult out{pool.with_weights(r.imitator), kept, r.transport.plan, r.transport.objective,
                            r.optimality_gap, r.transport.status == ot::Status::kOptimal};
  return out;
}

}  // namespace psd::algo
