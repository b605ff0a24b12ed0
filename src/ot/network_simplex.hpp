#pragma once
// Internal: dense transportation network simplex on an implicit complete
// bipartite graph (arc e = i * m + j from supply i to demand j; nothing stored
// per arc). Used by solve_exact(); callers must pass positive weights with
// equal totals.
#include <cstdint>
#include <vector>

namespace psd::ot::detail {

struct SimplexStats {
  bool optimal = false;
  long pivots = 0;
  long refreshes = 0;  // potential recomputations after a tree arc priced as eligible
};

class TransportSimplex {
 public:
  // cost: n x m row-major, a: n positive supplies, b: m positive demands.
  TransportSimplex(const double* cost, const double* a, const double* b, int n, int m);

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
  double arc_cost(int i, int j) const { return cost_[static_cast<std::int64_t>(i) * m_ + j]; }

  void build_northwest_tree();
  void rebuild_thread_and_depth();
  void recompute_flows();
  void recompute_potentials();
  std::int64_t find_entering_arc(int block_size);
  void pivot(int k, int l);

  const double* cost_;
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
};

}  // namespace psd::ot::detail
