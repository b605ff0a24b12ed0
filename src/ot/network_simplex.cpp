// The network simplex on dense costs (solve_exact); the method is described
// in network_simplex_impl.hpp.
#include "network_simplex_impl.hpp"

namespace psd::ot::detail {

double max_abs_cost(const double* cost, std::int64_t count) {
  double max_cost = 0;
#pragma omp simd reduction(max : max_cost)
  for (std::int64_t e = 0; e < count; ++e) max_cost = std::max(max_cost, std::abs(cost[e]));
  return max_cost;
}

template class TransportSimplex<DenseCost>;

}  // namespace psd::ot::detail
