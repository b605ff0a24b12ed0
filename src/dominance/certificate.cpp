#include "psd/dominance/certificate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "psd/core/error.hpp"
#include "psd/dominance/bound.hpp"
#include "psd/dominance/pareto.hpp"
#include "psd/dominance/match.hpp"

namespace psd::dominance {

namespace {
// masses within this of zero are rounding of the greedy's slacks (they join
// the mass at the unreachable best value, which only lowers the CMF)
constexpr double kMassTolerance = 1e-13;

// Replaces the slack w (a row-major array over axes d.., sizes[d..]) by the
// masses q >= 0 that the greedy assigns in lexicographic order: each grid
// point gets the largest mass that keeps the CMF of the masses so far at or
// below w at every point above it. The points below it in every coordinate
// come earlier in that order, so the result is a CMF G <= w that no single
// mass can be raised in. Where w is itself a CMF (eq. (37) for K <= 2) the
// greedy mass is exactly w's finite difference.
//
// The minimum slack over the upper orthant of (a, rest) separates: masses of
// earlier layers (first coordinate < a) add the same amount A(rest) to every
// point above, whatever its first coordinate, so the slack is
// min_{x >= a} w(x, .) - A(.) - (layer a's own masses), the same problem one
// axis down. Per level one suffix minimum and one prefix sum per remaining
// axis: O(K^2 * grid) in all.
void greedy_masses(std::span<double> w, std::span<const long> sizes) {
  if (sizes.empty()) {
    w[0] = std::max(w[0], 0.0);  // the slack left at this point (>= 0 up to rounding)
    return;
  }
  const long n = sizes[0];
  const auto layer = static_cast<std::size_t>(static_cast<long>(w.size()) / n);
  auto at = [&](long a) { return w.subspan(static_cast<std::size_t>(a) * layer, layer); };
  for (long a = n - 2; a >= 0; --a) {  // suffix minimum along this axis
    auto here = at(a);
    auto above = at(a + 1);
    for (std::size_t i = 0; i < layer; ++i) here[i] = std::min(here[i], above[i]);
  }
  const auto inner = sizes.subspan(1);
  std::vector<double> earlier(layer, 0.0), cmf(layer);
  for (long a = 0; a < n; ++a) {
    auto here = at(a);
    for (std::size_t i = 0; i < layer; ++i) here[i] -= earlier[i];
    greedy_masses(here, inner);
    // earlier += this layer's CMF over the remaining axes (prefix sums axis by axis)
    std::copy(here.begin(), here.end(), cmf.begin());
    for (std::size_t c = 0, stride = layer; c < inner.size(); ++c) {
      const auto size = static_cast<std::size_t>(inner[c]);
      stride /= size;
      for (std::size_t i = 0; i < layer; ++i)
        if ((i / stride) % size > 0) cmf[i] += cmf[i - stride];
    }
    for (std::size_t i = 0; i < layer; ++i) earlier[i] += cmf[i];
  }
}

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
  // its mass function: a maximal CMF below it, built greedily (see
  // greedy_masses); for K <= 2 these are its finite differences
  std::vector<long> sizes;
  for (const auto& values : axis) sizes.push_back(static_cast<long>(values.size()));
  greedy_masses(f, sizes);

  ShiftedDistribution out;
  out.grid_points = grid;
  std::vector<long> support;
  double finite_mass = 0;
  for (long cell = 0; cell < grid; ++cell) {
    const double m = f[static_cast<std::size_t>(cell)];
    if (m > kMassTolerance) {
      support.push_back(cell);
      finite_mass += m;
    }
  }
  const double extra = 1.0 - epsilon - finite_mass;
  out.extra_shift = extra > 1e-12 ? extra : 0.0;  // below that it is rounding
  out.unrealizable_mass = std::max(0.0, 1.0 - finite_mass);  // the epsilon at the unreachable best value (and rounding)
  std::vector<Eigen::RowVectorXd> reached, unreached;
  std::vector<double> reached_mass, unreached_mass;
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
    (realizable ? reached : unreached).push_back(sign * g);  // back to the demos' convention
    (realizable ? reached_mass : unreached_mass).push_back(m);
    if (!realizable) out.unrealizable_mass += m;
  }
  auto stack = [k](const std::vector<Eigen::RowVectorXd>& rows, const std::vector<double>& masses, Matrix& points,
                   Vector& mass) {
    points.resize(static_cast<Eigen::Index>(rows.size()), k);
    mass.resize(static_cast<Eigen::Index>(rows.size()));
    for (std::size_t i = 0; i < rows.size(); ++i) {
      points.row(static_cast<Eigen::Index>(i)) = rows[i];
      mass[static_cast<Eigen::Index>(i)] = masses[i];
    }
  };
  stack(reached, reached_mass, out.points, out.mass);
  stack(unreached, unreached_mass, out.unreachable_points, out.unreachable_mass);
  return out;
}

double certificate_epsilon(long n, long k, std::optional<double> epsilon, std::optional<double> confidence) {
  const EpsilonConfidence b = epsilon_and_confidence(n, k, epsilon, confidence);
  if (!(b.epsilon > 0 && b.epsilon <= 1)) {
    if (epsilon) throw InvalidArgument(fmt::format("epsilon must be in (0, 1], got {}", b.epsilon));
    throw InvalidArgument(fmt::format("confidence {} needs epsilon {:.4g} > 1 with N = {}: more demonstrations are needed",
                                      b.confidence, b.epsilon, n));
  }
  return b.epsilon;
}

GeneralizationCertificate certify_generalization(const SampleSet& imitator, const SampleSet& demos, double epsilon,
                                                 Sense sense) {
  require_same_features(imitator, demos);
  GeneralizationCertificate c;
  c.epsilon = epsilon;
  c.sense = sense;
  c.n_demos = demos.size();
  c.k = demos.num_features();
  c.confidence = generalization_confidence(c.n_demos, c.k, epsilon);
  const ShiftedDistribution shifted = shifted_distribution(demos, epsilon, sense);
  c.unrealizable_mass = shifted.unrealizable_mass;
  c.extra_shift = shifted.extra_shift;
  c.support_points = static_cast<int>(shifted.points.rows());
  c.grid_points = shifted.grid_points;

  MatchOptions exact;  // alpha ones, no margin
  exact.sense = sense;
  auto matched = [&](const Matrix& points, const Vector& mass) {
    const SampleSet target(points, mass, demos.names());
    return match(imitator, target, exact).value;
  };
  const double u = shifted.unrealizable_mass;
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
  c.certified = c.matched_value <= kCertifiedMatchedValue;
  return c;
}

}  // namespace psd::dominance
