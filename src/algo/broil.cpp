// BROIL's linear program with the Rockafellar-Uryasev form of CVaR:
//   CVaR_alpha(X) = max_sigma sigma - E[(sigma - X)_+] / (1 - alpha).
#include "psd/algo/broil.hpp"

#include "psd/core/error.hpp"

namespace psd::algo {

void BroilOptions::validate() const {
  if (!(lambda >= 0 && lambda <= 1)) throw InvalidArgument("BroilOptions.lambda must be in [0, 1]");
  if (!(alpha >= 0 && alpha < 1)) throw InvalidArgument("BroilOptions.alpha must be in [0, 1)");
}

BroilResult fit_broil(const env::GridWorld& world, const Matrix& posterior, const SampleSet& demos,
                      const BroilOptions& options) {
  options.validate();
  const int n = static_cast<int>(posterior.rows());
  if (n < 1 || posterior.cols() != 2) throw InvalidArgument("fit_broil: posterior must have rows of 2 cost weights");
  const Vector mu_e = demos.features().transpose() * demos.weights();
  // variables: occupancy x, expected features m = mu(x) (K), sigma, z (n)
  const int k = static_cast<int>(mu_e.size());
  OccupancyProgram op = occupancy_program(world, k + 1 + n);
  auto& p = op.program;
  const int m0 = op.num_occupancy, sigma = m0 + k, z0 = sigma + 1;
  const double w = 1.0 / n;
  std::vector<double> lo(p.row_lower.data(), p.row_lower.data() + p.num_rows);
  std::vector<double> hi(p.row_upper.data(), p.row_upper.data() + p.num_rows);
  // m_k - mu_k(x) = 0
  for (int f = 0; f < k; ++f) {
    const int row = p.num_rows++;
    p.a.push_back({row, m0 + f, 1.0});
    for (int v = 0; v < op.num_occupancy; ++v)
      if (op.feature_coefficients(f, v) != 0) p.a.push_back({row, v, -op.feature_coefficients(f, v)});
    lo.push_back(0);
    hi.push_back(0);
    p.col_lower[m0 + f] = -solvers::kInfinity;
  }
  // minimise the negated objective; the return of sample i is -theta_i . m
  const Vector mean_theta = posterior.colwise().mean().transpose();
  for (int f = 0; f < k; ++f) p.objective[m0 + f] = options.lambda * mean_theta[f];
  p.col_lower[sigma] = -solvers::kInfinity;
  p.objective[sigma] = -(1 - options.lambda);
  for (int i = 0; i < n; ++i) p.objective[z0 + i] = (1 - options.lambda) * w / (1 - options.alpha);
  // z_i >= sigma - X_i with X_i = theta_i . mu_E - theta_i . m
  for (int i = 0; i < n; ++i) {
    const int row = p.num_rows++;
    p.a.push_back({row, z0 + i, 1.0});
    p.a.push_back({row, sigma, -1.0});
    for (int f = 0; f < k; ++f) p.a.push_back({row, m0 + f, -posterior(i, f)});
    lo.push_back(-posterior.row(i).dot(mu_e.transpose()));
    hi.push_back(solvers::kInfinity);
  }
  p.row_lower = Eigen::Map<Vector>(lo.data(), p.num_rows);
  p.row_upper = Eigen::Map<Vector>(hi.data(), p.num_rows);
  const solvers::ClpSolution s = solvers::solve_with_clp(p);
  GridPolicy policy = policy_from_occupancy(world, s.x.head(op.num_occupancy));
  TrajectoryDistribution imitator = trajectory_distribution(world, policy);
  return {std::move(policy), std::move(imitator), -s.objective, s.optimal};
}

}  // namespace psd::algo
