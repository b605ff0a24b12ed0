#include "psd/dominance/certificate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "psd/core/error.hpp"
#include "psd/dominance/bound.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/dominance/subdominance.hpp"

namespace psd::dominance {

namespace {
// masses within this of zero are rounding of the finite differences
constexpr double kMassTolerance = 1e-13;
}  // namespace

ShiftedDistribution shifted_distribution(const SampleSet& demos, double epsilon, Sense sense, long max_grid_points) {
  if (!(epsilon > 0 && epsilon <= 1)) throw InvalidArgument(fmt::format("epsilon must be in (0, 1], got {}", epsilon));
  const int n = demos.size(), k = demos.num_features();
  const double sign = reward_sign(sense);  // work with rewards r = sign * f: higher is better
  const Matrix r = sign * demos.features();

  // the grid: the distinct values of each feature, and every demo's cell
  std::vector<std::vector<double>> axis(k);
  std::vector<long> stride(k);
  long grid = 1;
  for (int c = 0; c < k; ++c) {
    for (int j = 0; j < n; ++j) axis[c].push_back(r(j, c));  // (row-major: a column is strided)
    std::sort(axis[c].begin(), axis[c].end());
    axis[c].erase(std::unique(axis[c].begin(), axis[c].end()), axis[c].end());
    const long size = static_cast<long>(axis[c].size());
    if (grid > max_grid_points / size)
      throw InvalidArgument(fmt::format("the grid of eq. (37) would have more than {} points (distinct values per feature "
                                        "multiply: it grows as N^K); use fewer demonstrations or features",
                                        max_grid_points));
    grid *= size;
  }
  for (long c = k - 1, s = 1; c >= 0; --c) {
    stride[c] = s;
    s *= static_cast<long>(axis[c].size());
  }
  auto cell_of = [&](const auto& row) {
    long cell = 0;
    for (int c = 0; c < k; ++c) {
      const auto at = std::lower_bound(axis[c].begin(), axis[c].end(), row[c]) - axis[c].begin();
      cell += static_cast<long>(at) * stride[c];
    }
    return cell;
  };

  // empirical CMF F^N on the grid: the demos' masses, then prefix sums along every axis
  std::vector<double> f(static_cast<std::size_t>(grid), 0.0);
  for (int j = 0; j < n; ++j) f[static_cast<std::size_t>(cell_of(r.row(j)))] += demos.weights()[j];
  std::vector<long> index(k);
  auto for_each_cell = [&](auto&& visit) {  // visit(cell) in increasing cell order, `index` holding its coordinates
    std::fill(index.begin(), index.end(), 0);
    for (long cell = 0; cell < grid; ++cell) {
      visit(cell);
      for (int c = k - 1; c >= 0; --c) {
        if (++index[c] < static_cast<long>(axis[c].size())) break;
        index[c] = 0;
      }
    }
  };
  for (int c = 0; c < k; ++c)
    for_each_cell([&](long cell) {
      if (index[c] > 0) f[static_cast<std::size_t>(cell)] += f[static_cast<std::size_t>(cell - stride[c])];
    });
  // eq. (37): F^{N+} = [F^N - epsilon]_+ on the finite grid (the value 1 at the
  // all-infinite corner carries the epsilon taken away)
  for (double& v : f) v = std::max(v - epsilon, 0.0);
  // mass function by finite differences: undo the prefix sums, axis by axis,
  // from the top cell down (so each cell still sees its neighbour's CMF value)
  for (int c = 0; c < k; ++c) {
    for (int d = 0; d < k; ++d) index[d] = static_cast<long>(axis[d].size()) - 1;
    for (long cell = grid - 1; cell >= 0; --cell) {
      if (index[c] > 0) f[static_cast<std::size_t>(cell)] -= f[static_cast<std::size_t>(cell - stride[c])];
      for (int d = k - 1; d >= 0; --d) {
        if (--index[d] >= 0) break;
        index[d] = static_cast<long>(axis[d].size()) - 1;
      }
    }
  }

  ShiftedDistribution out;
  out.grid_points = grid;
  std::vector<long> support;
  double finite_mass = 0;
  for (long cell = 0; cell < grid; ++cell) {
    const double m = f[static_cast<std::size_t>(cell)];
    if (m < -kMassTolerance) out.negative_mass -= m;
    if (m > kMassTolerance) {
      support.push_back(cell);
      finite_mass += m;
    }
  }
  out.unrealizable_mass = std::max(0.0, 1.0 - finite_mass);  // the epsilon at the unreachable best value (and rounding)
  Matrix points(static_cast<Eigen::Index>(support.size()), k);
  Vector mass(static_cast<Eigen::Index>(support.size()));
  Eigen::Index kept = 0;
  for (long cell : support) {
    Eigen::RowVectorXd g(k);
    long rest = cell;
    for (int c = 0; c < k; ++c) {
      const long at = rest / stride[c];
      rest -= at * stride[c];
      g[c] = axis[c][static_cast<std::size_t>(at)];
    }
    bool realizable = false;  // some demonstration no worse than g in every feature
    for (int j = 0; j < n && !realizable; ++j) realizable = (r.row(j).array() >= g.array()).all();
    const double m = f[static_cast<std::size_t>(cell)];
    if (!realizable) {
      out.unrealizable_mass += m;
      continue;
    }
    points.row(kept) = sign * g;  // back to the demos' convention
    mass[kept] = m;
    ++kept;
  }
  out.points = points.topRows(kept);
  out.mass = mass.head(kept);
  return out;
}

GeneralizationCertificate certify_generalization(const SampleSet& imitator, const SampleSet& demos, double epsilon,
                                                 Sense sense) {
  require_same_features(imitator, demos);
  GeneralizationCertificate c;
  c.epsilon = epsilon;
  c.n_demos = demos.size();
  c.k = demos.num_features();
  c.confidence = generalization_confidence(c.n_demos, c.k, epsilon);
  const ShiftedDistribution shifted = shifted_distribution(demos, epsilon, sense);
  c.unrealizable_mass = shifted.unrealizable_mass;
  c.negative_mass = shifted.negative_mass;
  c.support_points = static_cast<int>(shifted.points.rows());
  c.grid_points = shifted.grid_points;

  const Vector ones = Vector::Ones(c.k);
  auto matched = [&](const Matrix& points, const Vector& mass) {
    const SampleSet target(points, mass, demos.names());
    return matched_subdominance(imitator, target, ones, 0.0, sense).value;
  };
  const double u = shifted.unrealizable_mass;
  if (shifted.negative_mass > kMassTolerance) {
    // K >= 3: [F^N - epsilon]_+ is not a CMF here (its finite differences are
    // negative), so eq. (37) defines no distribution to dominate: no certificate
    c.valid_distribution = false;
    c.matched_value = std::numeric_limits<double>::quiet_NaN();
    c.certified = false;
    return c;
  }
  if (u <= kMassTolerance) {
    c.matched_value = matched(shifted.points, shifted.mass);
  } else {
    // u goes to the realizable demonstration hardest to beat: only
    // Pareto-maximal ones can be the worst case (beating a better point is harder)
    c.matched_value = -1;
    const Eigen::Index s = shifted.points.rows();
    Matrix points(s + 1, c.k);
    Vector mass(s + 1);
    points.topRows(s) = shifted.points;
    mass.head(s) = shifted.mass;
    mass[s] = u;
    for (int j : pareto_front(demos, sense)) {
      points.row(s) = demos.features().row(j);
      const double v = matched(points, mass);
      if (v > c.matched_value) {
        c.matched_value = v;
        c.worst_case_demo = j;
      }
    }
  }
  c.certified = c.matched_value <= 1e-12;
  return c;
}

}  // namespace psd::dominance
