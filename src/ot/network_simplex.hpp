#pragma once
// Internal: transportation network simplex on an implicit complete bipartite
// graph (arc e = i * m + j from supply i to demand j; nothing stored per arc).
// The arc costs come from a cost model: any type with `double operator()(int
// i, int j)` and `const double* row(int i, int j0, int len, double* scratch)`
// (the costs C_i,j0 .. C_i,j0+len-1, in scratch or in place). DenseCost reads
// a row-major matrix (solve_exact); dominance's SubdominanceCost evaluates
// eq. (7) from the features (no N x M storage). The member templates are in
// network_simplex_impl.hpp. Callers must pass positive weights with equal
// totals.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace psd::ot::detail {

// C_ij from a row-major n x m matrix.
struct DenseCost {
  const double* cost;
  int m;
  double operator()(int i, int j) const { return cost[static_cast<std::int64_t>(i) * m + j]; }
  // the costs C_i,j0 .. C_i,j0+len-1, here without copying
  const double* row(int i, int j0, int /*len*/, double* /*scratch*/) const {
    return cost + static_cast<std::int64_t>(i) * m + j0;
  }
};

struct SimplexStats {
  bool optimal = false;
  long pivots = 0;
  long refreshes = 0;  // potential recomputations after a tree arc priced as eligible
};

template <class Cost>
class TransportSimplex {
 public:
  // a: n positive supplies, b: m positive demands; max_cost: an upper bound
  // on |C_ij| (it scales the eligibility tolerance).
  TransportSimplex(const Cost& cost, const double* a, const double* b, int n, int m, double max_cost);

  // At most max_steps pivots and potential refreshes together.
  SimplexStats run(long max_steps, int block_size);

  // An arc enters when its reduced cost is below -tolerance (default: 1e-12
  // times the largest |cost|). Tests set a negative value to make tree arcs
  // look eligible and exercise the refresh path.
  void set_eligibility_tolerance(double tolerance) { eligibility_tol_ = tolerance; }

  // After run(): the basic arcs with their flows (non-basic arcs carry zero)
  // and the potentials f (rows) and g (columns) with f_i + g_j <= C_ij.
  template <class Visit>
  void for_each_basic_arc(Visit&& visit) const {
    for (int x = 0; x < num_nodes_; ++x)
      if (parent_[x] >= 0) visit(supply_of(x), demand_of(x), flow_[x]);
  }
  double row_potential(int i) const { return -pot_[i]; }
  double col_potential(int j) const { return pot_[n_ + j]; }

 private:
  // the supply / demand endpoint of the tree arc joining x and parent(x)
  int supply_of(int x) const { return x < n_ ? x : parent_[x]; }
  int demand_of(int x) const { return (x < n_ ? parent_[x] : x) - n_; }
  double arc_cost(int i, int j) const { return cost_(i, j); }

  void build_northwest_tree();
  void rebuild_thread_and_depth();
  void recompute_flows();
  void recompute_potentials();
  std::int64_t find_entering_arc(int block_size);
  void pivot(int k, int l);

  Cost cost_;
  const double* a_;
  const double* b_;
  int n_, m_, num_nodes_;
  double eligibility_tol_ = 0;  // an arc enters when its reduced cost < -tol
  std::int64_t next_arc_ = 0;   // where the next pricing block starts

  // spanning tree, one entry per node (supplies 0..n-1, demands n..n+m-1);
  // the arc to the parent always runs supply -> demand and carries flow_[x]
  std::vector<int> parent_, depth_, thread_, rev_thread_;
  std::vector<double> flow_, pot_;  // reduced cost of i->j: C_ij + pot_i - pot_{n+j}
  // scratch for pivots
  std::vector<int> segment_, reordered_, stem_;
  std::vector<double> row_scratch_;  // a block of costs from the cost model
};

// The largest |C_ij| of a dense row-major matrix.
double max_abs_cost(const double* cost, std::int64_t count);

}  // namespace psd::ot::detail
