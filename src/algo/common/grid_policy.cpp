#include "psd/algo/common/grid_policy.hpp"

#include <map>

#include "psd/core/error.hpp"

namespace psd::algo {

using env::kNumGridActions;

TrajectoryDistribution trajectory_distribution(const env::GridWorld& world, const GridPolicy& policy) {
  const auto done = env::goal_arrivals(world, [&](int t, int cell, int a) { return policy.prob(t, cell, a); });
  if (done.empty()) throw InvalidArgument("trajectory_distribution: the policy never reaches the goal");
  Matrix f(static_cast<Eigen::Index>(done.size()), 2);
  Vector w(static_cast<Eigen::Index>(done.size()));
  Eigen::Index row = 0;
  double reach = 0;
  for (const auto& [wr, p] : done) {
    f(row, 0) = wr.first;
    f(row, 1) = wr.second;
    w[row++] = p;
    reach += p;
  }
  return {SampleSet(f, w, env::GridWorld::feature_names()), reach};
}

OccupancyProgram occupancy_program(const env::GridWorld& world, int extra) {
  const int h = world.horizon(), cells = world.num_cells();
  const int n_occ = h * cells * kNumGridActions;
  auto var = [&](int t, int s, int a) { return (t * cells + s) * kNumGridActions + a; };
  OccupancyProgram op;
  op.num_occupancy = n_occ;
  auto& p = op.program;
  p.objective = Vector::Zero(n_occ + extra);
  p.col_lower = Vector::Zero(n_occ + extra);
  p.col_upper = Vector::Constant(n_occ + extra, solvers::kInfinity);
  std::vector<double> lo, hi;
  int row = 0;
  for (int t = 0; t < h; ++t)
    for (int s = 0; s < cells; ++s) {
      if (s == world.goal()) {
        for (int a = 0; a < kNumGridActions; ++a) p.col_upper[var(t, s, a)] = 0;  // episode has ended
        continue;
      }
      // outflow at (t, s) equals the start mass (t = 0) or the inflow from t - 1
      for (int a = 0; a < kNumGridActions; ++a) p.a.push_back({row, var(t, s, a), 1.0});
      if (t > 0)
        for (int s2 = 0; s2 < cells; ++s2)
          for (int a = 0; a < kNumGridActions; ++a)
            if (s2 != world.goal() && world.step(s2, a) == s) p.a.push_back({row, var(t - 1, s2, a), -1.0});
      const double rhs = t == 0 && s == world.start() ? 1.0 : 0.0;
      lo.push_back(rhs);
      hi.push_back(rhs);
      ++row;
    }
  // every unit of mass enters the goal within the horizon
  for (int t = 0; t < h; ++t)
    for (int s = 0; s < cells; ++s)
      for (int a = 0; a < kNumGridActions; ++a)
        if (s != world.goal() && world.step(s, a) == world.goal()) p.a.push_back({row, var(t, s, a), 1.0});
  lo.push_back(1.0);
  hi.push_back(1.0);
  ++row;
  p.num_rows = row;
  p.row_lower = Eigen::Map<Vector>(lo.data(), row);
  p.row_upper = Eigen::Map<Vector>(hi.data(), row);
  op.feature_coefficients = Matrix::Zero(2, n_occ);
  for (int t = 0; t < h; ++t)
    for (int s = 0; s < cells; ++s)
      for (int a = 0; a < kNumGridActions; ++a) op.feature_coefficients.col(var(t, s, a)) = world.step_features(world.step(s, a));
  return op;
}

GridPolicy policy_from_occupancy(const env::GridWorld& world, const Vector& x) {
  GridPolicy pi{world.horizon(), world.num_cells(), {}};
  pi.probabilities.assign(static_cast<std::size_t>(world.horizon()) * world.num_cells() * kNumGridActions, 0.25);
  for (int t = 0; t < world.horizon(); ++t)
    for (int s = 0; s < world.num_cells(); ++s) {
      const std::size_t base = (static_cast<std::size_t>(t) * world.num_cells() + s) * kNumGridActions;
      double total = 0;
      for (int a = 0; a < kNumGridActions; ++a) total += std::max(x[static_cast<Eigen::Index>(base + a)], 0.0);
      if (total <= 1e-12) continue;
      for (int a = 0; a < kNumGridActions; ++a)
        pi.probabilities[base + a] = std::max(x[static_cast<Eigen::Index>(base + a)], 0.0) / total;
    }
  return pi;
}

}  // namespace psd::algo
