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

// The monotone (sorted) coupling of x and y: the optimal plan of the 1-D
// transport for any convex cost of x_i - y_j, so for the hinge. Pairs are
// (imitator row, demonstration row, mass).
struct Coupling {
  std::vector<int> i, j;
  std::vector<double> mass;
};

// Walks the monotone coupling given ascending orders; returns the hinge
// value sum mass [x_i - y_j]_+ and, when `out` is set, the coupling itself.
double walk_coupling(const Vector& x, const Vector& a, const std::vector<int>& ox, const Vector& y, const Vector& b,
                     const std::vector<int>& oy, Coupling* out) {
  if (out) {
    out->i.clear();
    out->j.clear();
    out->mass.clear();
  }
  std::size_t p = 0, q = 0;
  double left_x = a[ox[0]], left_y = b[oy[0]], value = 0;
  while (true) {
    const double mass = std::min(left_x, left_y);
    value += mass * std::max(x[ox[p]] - y[oy[q]], 0.0);
    if (out && mass > 0) {
      out->i.push_back(ox[p]);
      out->j.push_back(oy[q]);
      out->mass.push_back(mass);
    }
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
void resort_order(const Vector& keys, std::vector<int>& order);

// the ascending orders of x and y: sorted afresh when ox is empty, otherwise
// from the orders they hold (a nearby theta's)
void order_scores(const Vector& x, const Vector& y, std::vector<int>& ox, std::vector<int>& oy) {
  if (ox.empty()) {
    sort_order(x, ox);
    sort_order(y, oy);
  } else {
    resort_order(x, ox);
    resort_order(y, oy);
  }
}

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
  return walk_coupling(x, pr.a, ox, y, pr.b, oy, nullptr);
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
      order_scores(x, y, ox, oy);
      const double v = walk_coupling(x, pr.a, ox, y, pr.b, oy, nullptr);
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

// A box of theta on the face {theta_face = 1}: lo <= theta <= hi, lo and hi
// equal to 1 on the face's coordinate. Its orders are the sorted orders of
// the imitator's and the demonstrations' scores at its centre, from which its
// children's sorts start (a few swaps instead of a sort).
struct Region {
  Vector lo, hi;
  double upper = 0;
  std::vector<int> ox, oy;
  bool operator<(const Region& other) const { return upper < other.upper; }
};

// Bounds of one box, cheapest first:
//   f(c) at the centre c, by the sorted coupling gamma_c (a feasible value);
//   Lipschitz: f(theta) <= f(c) + sum_l L_l |theta_l - c_l|, with
//     L_l = sum_i a_i |u_il - m_l| + sum_j b_j |u_jl - m_l| (m_l: any centre;
//     |u_il - u_jl| <= |u_il - m_l| + |u_jl - m_l| bounds sum gamma |d_l| for
//     every coupling);
//   coupling: f(theta) <= g(theta) = sum gamma_c [theta.(u_i - u_j)]_+ for
//     every theta (f is the minimum over couplings), and g is convex, so its
//     maximum over the box is at a vertex;
//   Lemma B.1 on a box (one exact transport; the search uses it on the whole
//     cube when its budget runs out).
class BoxBounds {
 public:
  // boxes with more free coordinates get the per-pair bound instead of 2^free vertices
  static constexpr std::size_t kMaxVertexDims = 10;

  explicit BoxBounds(const Problem& pr) : pr_(pr), k_(static_cast<int>(pr.u_imit.cols())), lipschitz_(k_) {
    for (int l = 0; l < k_; ++l) {
      // the weighted median of the pooled column is the best centre; the mean is within a factor 2 and simpler
      const double m = 0.5 * (pr.a.dot(pr.u_imit.col(l)) + pr.b.dot(pr.u_demo.col(l)));
      lipschitz_[l] = pr.a.dot((pr.u_imit.col(l).array() - m).abs().matrix()) +
                      pr.b.dot((pr.u_demo.col(l).array() - m).abs().matrix());
    }
  }

  // f at theta, and the sorted orders there, sorted from `ox`, `oy` when they are not empty
  double value(const Vector& theta, std::vector<int>& ox, std::vector<int>& oy, Coupling* coupling) {
    x_.noalias() = pr_.u_imit * theta;
    y_.noalias() = pr_.u_demo * theta;
    order_scores(x_, y_, ox, oy);
    return walk_coupling(x_, pr_.a, ox, y_, pr_.b, oy, coupling);
  }

  double lipschitz(const Region& r, double centre_value) const {
    return centre_value + 0.5 * lipschitz_.dot(r.hi - r.lo);
  }

  // the coordinate to halve: the largest width times Lipschitz constant (a
  // feature that is constant contributes nothing, and is never split), the
  // widest among the free ones when all constants are zero
  int split_axis(const Region& r) const {
    const Vector width = r.hi - r.lo;
    int axis = 0;
    if (width.cwiseProduct(lipschitz_).maxCoeff(&axis) > 0) return axis;
    width.maxCoeff(&axis);
    return axis;
  }

  // max over the box's vertices of sum gamma [theta.(u_i - u_j)]_+
  double coupling_bound(const Region& r, const Coupling& g) {
    std::vector<int> free;
    for (int l = 0; l < k_; ++l)
      if (r.hi[l] > r.lo[l]) free.push_back(l);
    const auto pairs = static_cast<Eigen::Index>(g.mass.size());
    diff_.resize(pairs, k_);
    for (Eigen::Index p = 0; p < pairs; ++p) diff_.row(p) = pr_.u_imit.row(g.i[p]) - pr_.u_demo.row(g.j[p]);
    const Eigen::Map<const Vector> mass(g.mass.data(), pairs);
    if (free.size() > kMaxVertexDims) {
      // too many vertices: each pair's hinge maximised over the box on its own
      // (Lemma B.1's step with this coupling), O(pairs K), a weaker bound
      double total = 0;
      for (Eigen::Index p = 0; p < pairs; ++p) {
        double s = 0;
        for (int l = 0; l < k_; ++l) s += diff_(p, l) > 0 ? r.hi[l] * diff_(p, l) : r.lo[l] * diff_(p, l);
        total += mass[p] * std::max(s, 0.0);
      }
      return total;
    }
    double best = 0;
    Vector v = r.lo;
    for (unsigned mask = 0; mask < (1u << free.size()); ++mask) {
      for (std::size_t f = 0; f < free.size(); ++f) v[free[f]] = (mask >> f) & 1 ? r.hi[free[f]] : r.lo[free[f]];
      scores_.noalias() = diff_ * v;
      best = std::max(best, mass.dot(scores_.cwiseMax(0.0)));
    }
    return best;
  }

  // Lemma B.1 on a box: OT with cost [max_{theta in box} theta.(u_i - u_j)]_+
  double lemma_b1(const Region& r) const {
    const Eigen::Index n = pr_.u_imit.rows(), m = pr_.u_demo.rows();
    Matrix cost(n, m);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < m; ++j) {
        double s = 0;
        for (int l = 0; l < k_; ++l) {
          const double d = pr_.u_imit(i, l) - pr_.u_demo(j, l);
          s += d > 0 ? r.hi[l] * d : r.lo[l] * d;
        }
        cost(i, j) = std::max(s, 0.0);
      }
    return ot::solve_exact(pr_.a, pr_.b, cost).value;
  }

 private:
  const Problem& pr_;
  int k_;
  Vector lipschitz_;
  Vector x_, y_, scores_;
  Matrix diff_;
};

PssResult solve_branch_and_bound(const Problem& pr, const PssOptions& options) {
  const int k = static_cast<int>(pr.u_imit.cols());
  PssResult best;
  best.method = "branch-and-bound";
  best.lower = -1;
  std::vector<int> ox, oy;
  BoxBounds bounds(pr);
  // warm: sort from the orders of the previous call (a nearby theta)
  auto consider = [&](Vector theta, bool warm = false) {
    const double mx = theta.maxCoeff();
    if (!(mx > 0)) return false;
    theta /= mx;  // homogeneity: scaling up to the face never lowers the value
    if (!warm) {
      ox.clear();
      oy.clear();
    }
    const double v = bounds.value(theta, ox, oy, nullptr);
    if (v <= best.lower) return false;
    best.lower = v;
    best.theta = theta;
    return true;
  };
  // a good lower bound early: the cube's non-zero vertices (up to K = 12;
  // beyond, the K unit vectors and the all-ones vector, so that every K has a
  // feasible theta), random directions, then a local ascent from the best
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
  // pattern search on the free coordinates of the incumbent's face: steps of
  // +-delta, delta halved when no step improves
  const auto ascend = [&] {
    int face = 0;
    best.theta.maxCoeff(&face);
    for (double delta = 0.125; delta > 1e-10; delta *= 0.5)
      for (bool improved = true; improved;) {
        improved = false;
        for (int l = 0; l < k; ++l)
          for (double step : {delta, -delta}) {
            if (l == face) continue;
            Vector theta = best.theta;
            theta[l] = std::clamp(theta[l] + step, 0.0, 1.0);
            improved = consider(theta, true) || improved;
          }
      }
  };
  ascend();

  std::priority_queue<Region> open;
  // regions dropped because their bound is within the tolerance of the lower
  // bound still count towards the upper bound: it stays certified
  double pruned_upper = -1;
  Coupling coupling;
  // bounds a box (its sorts start from the orders it carries: its parent's) and queues it unless it is pruned
  const auto bound_and_queue = [&](Region r, double parent_upper) {
    ++best.nodes;
    const Vector centre = 0.5 * (r.lo + r.hi);
    const double fc = bounds.value(centre, r.ox, r.oy, &coupling);
    if (fc > best.lower) {
      best.lower = fc;
      best.theta = centre;
    }
    const auto prunes = [&](double u) { return u <= best.lower + options.tolerance * (1 + u); };
    r.upper = std::min(parent_upper, bounds.lipschitz(r, fc));
    if (!prunes(r.upper)) r.upper = std::min(r.upper, bounds.coupling_bound(r, coupling));
    r.upper = std::max(r.upper, fc);  // rounding: a box's bound is never below its own centre's value
    if (prunes(r.upper))
      pruned_upper = std::max(pruned_upper, r.upper);
    else
      open.push(std::move(r));
  };
  for (int face = 0; face < k; ++face) {
    Region r{Vector::Zero(k), Vector::Ones(k), 0, {}, {}};
    r.lo[face] = 1;
    bound_and_queue(std::move(r), INFINITY);
  }
  double upper = best.lower;
  while (!open.empty()) {
    upper = std::max({open.top().upper, best.lower, pruned_upper});
    if (upper - best.lower <= options.tolerance * (1 + upper)) break;
    if (best.nodes >= options.max_nodes) break;
    if (options.on_progress && best.nodes % options.progress_every < 2) options.on_progress(best.nodes, best.lower, upper);
    Region top = open.top();
    open.pop();
    // halve the coordinate that moves the objective most; the children start from this box's orders
    const int axis = bounds.split_axis(top);
    const double mid = 0.5 * (top.lo[axis] + top.hi[axis]);
    for (int side = 0; side < 2; ++side) {
      Region child{top.lo, top.hi, 0, top.ox, top.oy};
      (side == 0 ? child.hi : child.lo)[axis] = mid;
      bound_and_queue(std::move(child), top.upper);
    }
  }
  best.upper = std::max({open.empty() ? best.lower : open.top().upper, best.lower, pruned_upper});
  best.exact = best.upper - best.lower <= options.tolerance * (1 + best.upper);
  if (!best.exact) {
    // the budget ran out: Lemma B.1 on the whole cube (matched subdominance
    // with alpha = 1, beta = 0) is an upper bound too, and can be the tighter one
    Region cube{Vector::Zero(k), Vector::Ones(k), 0, {}, {}};
    best.upper = std::max(best.lower, std::min(best.upper, bounds.lemma_b1(cube)));
    best.exact = best.upper - best.lower <= options.tolerance * (1 + best.upper);
  }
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
