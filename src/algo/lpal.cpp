// LPAL, Syed, Bowling & Schapire (2008), "Apprenticeship learning using
// linear programming", in the finite-horizon episodic form of our grid MDPs.
#include "psd/algo/lpal.hpp"

namespace psd::algo {

LpalResult fit_lpal(const env::GridWorld& world, const SampleSet& demos) {
  const Vector mu_e = demos.features().transpose() * demos.weights();
  OccupancyProgram op = occupancy_program(world, 1);
  auto& p = op.program;
  const int b = op.num_occupancy;  // the margin variable B, free
  p.col_lower[b] = -solvers::kInfinity;
  p.objective[b] = -1.0;  // maximise B
  // B + mu_k(x) <= mu_E,k for each cost feature k
  std::vector<double> lo(p.row_lower.data(), p.row_lower.data() + p.num_rows);
  std::vector<double> hi(p.row_upper.data(), p.row_upper.data() + p.num_rows);
  for (int k = 0; k < mu_e.size(); ++k) {
    const int row = p.num_rows++;
    p.a.push_back({row, b, 1.0});
    for (int v = 0; v < op.num_occupancy; ++v)
      if (op.feature_coefficients(k, v) != 0) p.a.push_back({row, v, op.feature_coefficients(k, v)});
    lo.push_back(-solvers::kInfinity);
    hi.push_back(mu_e[k]);
  }
  p.row_lower = Eigen::Map<Vector>(lo.data(), p.num_rows);
  p.row_upper = Eigen::Map<Vector>(hi.data(), p.num_rows);
  const solvers::ClpSolution s = solvers::solve_with_clp(p);
  const Vector x = s.x.head(op.num_occupancy);
  GridPolicy policy = policy_from_occupancy(world, x);
  TrajectoryDistribution imitator = trajectory_distribution(world, policy);
  return {std::move(policy), std::move(imitator), s.x[b], op.feature_coefficients * x, s.optimal};
}

}  // namespace psd::algo
