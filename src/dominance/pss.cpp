// Pluralistic stochastic subdominance (Definition 3.2) as a certified bracket.
#include "psd/dominance/pss.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <queue>

#include <fmt/format.h>

#include "psd/core/error.hpp"
#include "psd/core/rng.hpp"
#include "psd/ot/exact.hpp"

namespace psd::dominance {

void PssOptions::validate() const {
  if (max_nodes < 1) throw InvalidArgument(fmt::format("PssOptions.max_nodes must be >= 1, got {}", max_nodes));
  if (progress_every < 1) throw InvalidArgument(fmt::format("PssOptions.progress_every must be >= 1, got {}", progress_every));
  if (random_starts < 0) throw InvalidArgument(fmt::format("PssOptions.random_starts must be >= 0, got {}", random_starts));
  if (!(tolerance >= 0)) throw InvalidArgument(fmt::format("PssOptions.tolerance must be >= 0, got {}", tolerance));
}

namespace {

// "Badness" features u = -s f: the pair cost is [theta.(u_i - u_j)]_+ in both senses.
struct Problem {
  Matrix u_imit, u_demo;  // N x K, M x K
  Vector a, b;            // probabilities
};

Problem make_problem(const SampleSet& imitator, const SampleSet& demos, Sense sense) {
  require_same_features(imitator, demos);
  const double s = -reward_sign(sense);
  return {s * imitator.features(), s * demos.features(), imitator.weights(), demos.weights()};
}

// sum over the monotone coupling of mass * [x - y]_+, given index orders that
// sort x and y ascending
double hinge_value(const Vector& x, const Vector& a, const std::vector<int>& ox, const Vector& y, const Vector& b,
                   const std::vector<int>& oy) {
  std::size_t p = 0, q = 0;
  double left_x = a[ox[0]], left_y = b[oy[0]], value = 0;
  while (true) {
    const double mass = std::min(left_x, left_y);
    value += mass * std::max(x[ox[p]] - y[oy[q]], 0.0);
    left_x -= mass;
    left_y -= mass;
    if (left_x <= 0) {
      if (++p == ox.size()) break;
      left_x = a[ox[p]];
    }
    if (left_y <= 0) {
      if (++q == oy.size()) break;
      left_y = b[oy[q]];
    }
  }
  return value;
}

void sort_order(const Vector& keys, std::vector<int>& order) {
  order.resize(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int p, int q) { return keys[p] < keys[q]; });
}

// insertion sort from the previous order: O(n + inversions)
void resort_order(const Vector& keys, std::vector<int>& order) {
  for (std::size_t i = 1; i < order.size(); ++i) {
    const int v = order[i];
    std::size_t j = i;
    while (j > 0 && keys[order[j - 1]] > keys[v]) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = v;
  }
}

double objective(const Problem& pr, const Vector& theta) {
  const Vector x = pr.u_imit * theta, y = pr.u_demo * theta;
  std::vector<int> ox, oy;
  sort_order(x, ox);
  sort_order(y, oy);
  return hinge_value(x, pr.a, ox, y, pr.b, oy);
}

// t in (0, 1) where two rows of u swap order along theta = e_fixed + t e_free
void swap_points(const Matrix& u, int fixed, int free, std::vector<double>& out) {
  for (Eigen::Index p = 0; p < u.rows(); ++p)
    for (Eigen::Index q = p + 1; q < u.rows(); ++q) {
      const double slope = u(q, free) - u(p, free);
      if (slope == 0) continue;
      const double t = (u(p, fixed) - u(q, fixed)) / slope;
      if (t > 0 && t < 1) out.push_back(t);
    }
}

PssResult solve_k2(const Problem& pr) {
  PssResult best;
  best.method = "k2-breakpoints";
  best.lower = -1;
  std::vector<int> ox, oy;
  for (int fixed = 0; fixed < 2; ++fixed) {
    const int free = 1 - fixed;
    std::vector<double> ts{0.0, 1.0};
    swap_points(pr.u_imit, fixed, free, ts);
    swap_points(pr.u_demo, fixed, free, ts);
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    Vector theta(2);
    ox.clear();
    oy.clear();
    for (double t : ts) {
      theta[fixed] = 1;
      theta[free] = t;
      const Vector x = pr.u_imit * theta, y = pr.u_demo * theta;
      if (ox.empty()) {
        sort_order(x, ox);
        sort_order(y, oy);
      } else {
        resort_order(x, ox);
        resort_order(y, oy);
      }
      const double v = hinge_value(x, pr.a, ox, y, pr.b, oy);
      ++best.nodes;
      if (v > best.lower) {
        best.lower = v;
        best.theta = theta;
      }
    }
  }
  best.upper = best.lower;
  best.exact = true;
  return best;
}

struct Region {
  Vector lo, hi;
  double upper;
  bool operator<(const Region& other) const { return upper < other.upper; }
};

// Lemma B.1 on a box: OT with cost [max_{theta in box} theta.(u_i - u_j)]_+
double region_bound(const Problem& pr, const Vector& lo, const Vector& hi) {
  const Eigen::Index n = pr.u_imit.rows(), m = pr.u_demo.rows(), k = pr.u_imit.cols();
  Matrix cost(n, m);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < m; ++j) {
      double s = 0;
      for (Eigen::Index l = 0; l < k; ++l) {
        const double d = pr.u_imit(i, l) - pr.u_demo(j, l);
        s += d > 0 ? hi[l] * d : lo[l] * d;
      }
      cost(i, j) = std::max(s, 0.0);
    }
  return ot::solve_exact(pr.a, pr.b, cost).value;
}

PssResult solve_branch_and_bound(const Problem& pr, const PssOptions& options) {
  const int k = static_cast<int>(pr.u_imit.cols());
  PssResult best;
  best.method = "branch-and-bound";
  best.lower = -1;
  auto consider = [&](Vector theta) {
    const double mx = theta.maxCoeff();
    if (!(mx > 0)) return;
    theta /= mx;  // homogeneity: scaling up to the face never lowers the value
    const double v = objective(pr, theta);
    if (v > best.lower) {
      best.lower = v;
      best.theta = theta;
    }
  };
  // initial lower bound: the cube's non-zero vertices (up to K = 12; beyond,
  // the K unit vectors and the all-ones vector, so that every K has a
  // feasible theta) and random directions
  if (k > 12) {
    for (int l = 0; l < k; ++l) consider(Vector::Unit(k, l));
    consider(Vector::Ones(k));
  } else
    for (int mask = 1; mask < (1 << k); ++mask) {
      Vector theta(k);
      for (int l = 0; l < k; ++l) theta[l] = (mask >> l) & 1;
      consider(theta);
    }
  Rng rng(options.seed);
  for (int r = 0; r < options.random_starts; ++r) consider(rng.dirichlet_ones(k));

  std::priority_queue<Region> open;
  for (int face = 0; face < k; ++face) {
    Vector lo = Vector::Zero(k), hi = Vector::Ones(k);
    lo[face] = 1;
    const double ub = region_bound(pr, lo, hi);
    ++best.nodes;
    open.push({lo, hi, ub});
  }
  // regions dropped because their bound is within the tolerance of the lower
  // bound still count towards the upper bound: it stays certified
  double pruned_upper = -1;
  double upper = open.top().upper;
  while (!open.empty()) {
    Region top = open.top();
    upper = std::max({top.upper, best.lower, pruned_upper});
    if (upper - best.lower <= options.tolerance * (1 + upper)) break;
    if (best.nodes >= options.max_nodes) break;
    if (options.on_progress && best.nodes % options.progress_every < 2) options.on_progress(best.nodes, best.lower, upper);
    open.pop();
    // split the widest free coordinate in half
    int axis = 0;
    (top.hi - top.lo).maxCoeff(&axis);
    const double mid = 0.5 * (top.lo[axis] + top.hi[axis]);
    for (int side = 0; side < 2; ++side) {
      Region child{top.lo, top.hi, 0};
      (side == 0 ? child.hi : child.lo)[axis] = mid;
      child.upper = std::min(top.upper, region_bound(pr, child.lo, child.hi));
      ++best.nodes;
      consider(0.5 * (child.lo + child.hi));
      if (child.upper > best.lower + options.tolerance * (1 + child.upper)) open.push(std::move(child));
      else pruned_upper = std::max(pruned_upper, child.upper);
    }
  }
  best.upper = std::max({open.empty() ? best.lower : open.top().upper, best.lower, pruned_upper});
  best.exact = best.upper - best.lower <= options.tolerance * (1 + best.upper);
  return best;
}

}  // namespace

double pss_objective(const SampleSet& imitator, const SampleSet& demos, const Vector& theta, Sense sense) {
  const Problem pr = make_problem(imitator, demos, sense);
  if (theta.size() != pr.u_imit.cols() || (theta.array() < 0).any() || !theta.allFinite())
    throw InvalidArgument("pss_objective: theta must have K finite entries >= 0");
  return objective(pr, theta);
}

PssResult pluralistic_subdominance(const SampleSet& imitator, const SampleSet& demos, Sense sense,
                                   const PssOptions& options) {
  options.validate();
  const Problem pr = make_problem(imitator, demos, sense);
  const int k = static_cast<int>(pr.u_imit.cols());
  if (k == 1) {
    PssResult r;
    r.method = "k1";
    r.theta = Vector::Ones(1);
    r.lower = r.upper = objective(pr, r.theta);
    r.exact = true;
    r.nodes = 1;
    return r;
  }
  if (k == 2) return solve_k2(pr);
  return solve_branch_and_bound(pr, options);
}

}  // namespace psd::dominance
