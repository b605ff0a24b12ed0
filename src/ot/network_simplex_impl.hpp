#pragma once
// Internal: the transportation network simplex's member templates, written
// for psd. Included by the translation units that instantiate it for a cost
// model: network_simplex.cpp (DenseCost) and the subdominance of eq. (7)
// (src/dominance/subdominance.cpp).
// Method: the primal network simplex on a spanning-tree basis (Dantzig; see
// Ahuja, Magnanti & Orlin, "Network Flows", ch. 11) with strongly feasible
// trees (Cunningham 1976) against cycling and block pricing. The initial
// basis is the north-west corner rule, which is already a strongly feasible
// tree when ties advance the column. The tree is stored as parent, depth and
// a doubly linked preorder ("thread"); a pivot re-roots the cut subtree by
// rearranging contiguous blocks of its old preorder, so a pivot costs
// O(depth + size of the moved subtree).
#include <algorithm>
#include <cmath>
#include <limits>

#include "network_simplex.hpp"
#include "psd/core/error.hpp"
#include "psd/core/interrupt.hpp"

namespace psd::ot::detail {

template <class Cost>
TransportSimplex<Cost>::TransportSimplex(const Cost& cost, const double* a, const double* b, int n, int m, double max_cost)
    : cost_(cost), a_(a), b_(b), n_(n), m_(m), num_nodes_(n + m) {
  parent_.assign(num_nodes_, -1);
  depth_.assign(num_nodes_, 0);
  thread_.assign(num_nodes_, 0);
  rev_thread_.assign(num_nodes_, 0);
  flow_.assign(num_nodes_, 0.0);
  pot_.assign(num_nodes_, 0.0);
  eligibility_tol_ = 1e-12 * std::max(max_cost, 1e-300);
}

template <class Cost>
void TransportSimplex<Cost>::build_northwest_tree() {
  // Visit rows by increasing mean cost and columns by decreasing mean cost:
  // the staircase then pairs the rows that are cheap everywhere with the
  // columns that are expensive everywhere, the comonotone coupling that is
  // optimal for costs like the subdominance [f_i - f_j]_+ in one feature and
  // close to it for a few. Any order gives a valid strongly feasible start;
  // this one needs fewer pivots (docs/performance.md).
  std::vector<double> row_mean(n_, 0.0), col_mean(m_, 0.0);
  row_scratch_.resize(static_cast<std::size_t>(m_));  // a whole row: every pricing chunk fits
  for (int r = 0; r < n_; ++r) {
    const double* c = cost_.row(r, 0, m_, row_scratch_.data());
    double s = 0;
    for (int q = 0; q < m_; ++q) {
      s += c[q];
      col_mean[q] += c[q];
    }
    row_mean[r] = s;
  }
  std::vector<int> rows(n_), cols(m_);
  for (int r = 0; r < n_; ++r) rows[r] = r;
  for (int q = 0; q < m_; ++q) cols[q] = q;
  std::stable_sort(rows.begin(), rows.end(), [&](int x, int y) { return row_mean[x] < row_mean[y]; });
  std::stable_sort(cols.begin(), cols.end(), [&](int x, int y) { return col_mean[x] > col_mean[y]; });

  // walk the staircase from (rows[0], cols[0]); the root is supply rows[0]
  double total = 0;
  for (int r = 0; r < n_; ++r) total += a_[r];
  const double tie_tol = 1e-13 * total;
  int i = 0, j = 0;
  double row_left = a_[rows[0]], col_left = b_[cols[0]];
  parent_[n_ + cols[0]] = rows[0];
  while (i < n_ - 1 || j < m_ - 1) {
    const double moved = std::min(row_left, col_left);
    row_left -= moved;
    col_left -= moved;
    const bool column_done = col_left <= tie_tol;
    if ((column_done && j < m_ - 1) || i == n_ - 1) {
      ++j;  // new column joins under the current row (zero flow if the row is done too)
      parent_[n_ + cols[j]] = rows[i];
      col_left += b_[cols[j]];
    } else {
      ++i;  // new row joins under the current column, which still has mass
      parent_[rows[i]] = n_ + cols[j];
      row_left += a_[rows[i]];
    }
  }
  rebuild_thread_and_depth();
  recompute_flows();
  recompute_potentials();
}

template <class Cost>
void TransportSimplex<Cost>::rebuild_thread_and_depth() {
  // children lists from parents, then an iterative preorder from the root
  std::vector<int> first_child(num_nodes_, -1), next_sibling(num_nodes_, -1);
  int root = -1;
  for (int x = num_nodes_ - 1; x >= 0; --x) {
    if (parent_[x] < 0) {
      root = x;
      continue;
    }
    next_sibling[x] = first_child[parent_[x]];
    first_child[parent_[x]] = x;
  }
  PSD_ASSERT(root >= 0, "spanning tree has no root");
  std::vector<int> stack{root};
  int prev = -1;
  int first = root;
  depth_[root] = 0;
  while (!stack.empty()) {
    const int x = stack.back();
    stack.pop_back();
    if (prev >= 0) {
      thread_[prev] = x;
      rev_thread_[x] = prev;
    }
    prev = x;
    // push children in reverse so the first child is visited first
    int count = 0;
    for (int c = first_child[x]; c >= 0; c = next_sibling[c]) {
      depth_[c] = depth_[x] + 1;
      stack.push_back(c);
      ++count;
    }
    std::reverse(stack.end() - count, stack.end());
  }
  thread_[prev] = first;
  rev_thread_[first] = prev;
}

template <class Cost>
void TransportSimplex<Cost>::recompute_flows() {
  // subtree net supply, children before parents (reverse preorder)
  std::vector<double> net(num_nodes_);
  for (int x = 0; x < num_nodes_; ++x) net[x] = x < n_ ? a_[x] : -b_[x - n_];
  int root = 0;
  while (parent_[root] >= 0) root = parent_[root];
  for (int x = rev_thread_[root];; x = rev_thread_[x]) {
    if (x == root) break;
    const double f = x < n_ ? net[x] : -net[x];
    flow_[x] = std::max(f, 0.0);
    net[parent_[x]] += net[x];
  }
}

template <class Cost>
void TransportSimplex<Cost>::recompute_potentials() {
  int root = 0;
  while (parent_[root] >= 0) root = parent_[root];
  pot_[root] = 0;
  for (int x = thread_[root]; x != root; x = thread_[x]) {
    const int p = parent_[x];
    pot_[x] = x < n_ ? pot_[p] - arc_cost(x, p - n_) : pot_[p] + arc_cost(p, x - n_);
  }
}

template <class Cost>
std::int64_t TransportSimplex<Cost>::find_entering_arc(int block_size) {
  const std::int64_t total = static_cast<std::int64_t>(n_) * m_;
  const double* pot_demand = pot_.data() + n_;
  std::int64_t e = next_arc_;
  std::int64_t scanned = 0, in_block = 0, best_arc = -1;
  double best = -eligibility_tol_;
  while (scanned < total) {
    const int i = static_cast<int>(e / m_);
    const int j = static_cast<int>(e - static_cast<std::int64_t>(i) * m_);
    const std::int64_t len = std::min<std::int64_t>({m_ - j, total - scanned, block_size - in_block});
    const double* c = cost_.row(i, j, static_cast<int>(len), row_scratch_.data());
    const double* g = pot_demand + j;
    const double f = pot_[i];
    // vectorised minimum of the chunk's reduced costs, then locate it
    double chunk_min = best;
#pragma omp simd reduction(min : chunk_min)
    for (std::int64_t t = 0; t < len; ++t) chunk_min = std::min(chunk_min, c[t] + f - g[t]);
    if (chunk_min < best) {
      std::int64_t t = 0;
      while (c[t] + f - g[t] != chunk_min) ++t;
      best = chunk_min;
      best_arc = e + t;
    }
    e += len;
    if (e == total) e = 0;
    scanned += len;
    in_block += len;
    if (in_block == block_size) {
      if (best_arc >= 0) break;
      in_block = 0;
    }
  }
  next_arc_ = e;
  return best_arc;
}

template <class Cost>
void TransportSimplex<Cost>::pivot(int k, int l) {
  // apex of the cycle formed by the entering arc k -> l
  int u = k, v = l;
  while (u != v) {
    if (depth_[u] > depth_[v]) u = parent_[u];
    else if (depth_[v] > depth_[u]) v = parent_[v];
    else { u = parent_[u]; v = parent_[v]; }
  }
  const int apex = u;

  // leaving arc: the last blocking arc met when walking the cycle from the
  // apex along the orientation of k -> l (strongly feasible rule)
  double delta = std::numeric_limits<double>::infinity();
  int u_out = -1;
  bool out_on_k_side = true;
  for (int x = k; x != apex; x = parent_[x])  // flow runs parent -> x here
    if (x < n_ && flow_[x] < delta) { delta = flow_[x]; u_out = x; }
  for (int x = l; x != apex; x = parent_[x])  // flow runs x -> parent here
    if (x >= n_ && flow_[x] <= delta) { delta = flow_[x]; u_out = x; out_on_k_side = false; }
  PSD_ASSERT(u_out >= 0, "network simplex found no blocking arc");

  // augment around the cycle
  if (delta > 0) {
    for (int x = k; x != apex; x = parent_[x]) flow_[x] += x < n_ ? -delta : delta;
    for (int x = l; x != apex; x = parent_[x]) flow_[x] += x < n_ ? delta : -delta;
  }
  const int u_in = out_on_k_side ? k : l;  // entering endpoint inside the cut subtree
  const int v_in = out_on_k_side ? l : k;

  // the cut subtree in old preorder, and the stem u_in -> ... -> u_out
  segment_.clear();
  const int top_depth = depth_[u_out];
  int x = u_out;
  do {
    segment_.push_back(x);
    x = thread_[x];
  } while (depth_[x] > top_depth);
  const int after_segment = x;
  stem_.clear();
  for (int s = u_in; s != u_out; s = parent_[s]) stem_.push_back(s);
  stem_.push_back(u_out);

  // new preorder: for each stem node, itself and its old descendants outside
  // the previous stem node's subtree, as contiguous blocks of the old order
  reordered_.clear();
  const int seg_size = static_cast<int>(segment_.size());
  int prev_start = 0, prev_end = 0;  // old range of the previous stem node's subtree
  const int new_top_depth = depth_[v_in] + 1;
  for (std::size_t t = 0; t < stem_.size(); ++t) {
    const int s = stem_[t];
    int start = prev_start;
    if (t == 0) {
      // position of u_in inside the segment
      start = 0;
      while (segment_[start] != s) ++start;
      prev_end = start + 1;
    } else {
      while (segment_[start] != s) --start;
    }
    int end = std::max(prev_end, start + 1);
    while (end < seg_size && depth_[segment_[end]] > depth_[s]) ++end;
    const int shift = new_top_depth + static_cast<int>(t) - depth_[s];
    auto take = [&](int from, int to) {
      for (int p = from; p < to; ++p) {
        const int y = segment_[p];
        reordered_.push_back(y);
        depth_[y] += shift;  // safe: depths are only read at unvisited positions
      }
    };
    if (t == 0) {
      take(start, end);
    } else {
      take(start, prev_start);
      take(prev_end, end);
    }
    prev_start = start;
    prev_end = end;
  }
  PSD_ASSERT(static_cast<int>(reordered_.size()) == seg_size, "pivot lost subtree nodes");

  // reverse parents and flows along the stem; hang u_in below v_in
  for (std::size_t t = stem_.size() - 1; t >= 1; --t) {
    parent_[stem_[t]] = stem_[t - 1];
    flow_[stem_[t]] = flow_[stem_[t - 1]];
  }
  parent_[u_in] = v_in;
  flow_[u_in] = delta;

  // splice the subtree out of the thread and back in right after v_in
  const int before = rev_thread_[u_out];
  thread_[before] = after_segment;
  rev_thread_[after_segment] = before;
  const int old_next = thread_[v_in];
  int prev = v_in;
  for (int y : reordered_) {
    thread_[prev] = y;
    rev_thread_[y] = prev;
    prev = y;
  }
  thread_[prev] = old_next;
  rev_thread_[old_next] = prev;

  // shift the moved subtree's potentials so the entering arc has zero reduced cost
  const double c = arc_cost(k, l - n_);
  const double sigma = u_in == l ? pot_[k] + c - pot_[l] : pot_[l] - c - pot_[k];
  for (int y : reordered_) pot_[y] += sigma;
}

template <class Cost>
SimplexStats TransportSimplex<Cost>::run(long max_steps, int block_size) {
  SimplexStats stats;
  if (block_size <= 0) {
    const double arcs = static_cast<double>(n_) * m_;
    // a third of sqrt(arcs): measured fastest at 1000^2 and 3000^2 (docs/performance.md)
    block_size = static_cast<int>(std::max(64.0, std::sqrt(arcs) / 3.0));
  }
  build_northwest_tree();
  // refreshes count against the budget too: a refresh that does not make the
  // arc ineligible (potentials beyond the tolerance's precision) would
  // otherwise repeat forever
  while (stats.pivots + stats.refreshes < max_steps) {
    const std::int64_t e = find_entering_arc(block_size);
    if (e < 0) {
      stats.optimal = true;
      break;
    }
    const int k = static_cast<int>(e / m_);
    const int l = n_ + static_cast<int>(e - static_cast<std::int64_t>(k) * m_);
    if (parent_[k] == l || parent_[l] == k) {
      // a tree arc looked eligible: potentials drifted, refresh them
      recompute_potentials();
      ++stats.refreshes;
      continue;
    }
    pivot(k, l);
    ++stats.pivots;
    if ((stats.pivots & 1023) == 0) check_interrupt();  // Ctrl-C from Python (psd/core/interrupt.hpp)
  }
  return stats;
}

}  // namespace psd::ot::detail
