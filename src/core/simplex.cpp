#include "psd/core/simplex.hpp"

#include <algorithm>
#include <functional>

namespace psd {

void project_to_simplex(const double* v, int n, double mass, double* out, std::vector<double>& scratch) {
  scratch.assign(v, v + n);
  std::sort(scratch.begin(), scratch.end(), std::greater<>());
  double cumulative = 0, tau = 0;
  for (int k = 0; k < n; ++k) {
    cumulative += scratch[k];
    const double candidate = (cumulative - mass) / (k + 1);
    if (k + 1 == n || scratch[k + 1] <= candidate) {
      tau = candidate;
      break;
    }
  }
  for (int i = 0; i < n; ++i) out[i] = std::max(v[i] - tau, 0.0);
}

}  // namespace psd
