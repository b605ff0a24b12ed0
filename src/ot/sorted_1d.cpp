// One-dimensional OT by the monotone (north-west corner on sorted values)
// coupling, optimal for convex costs of x - y.
#include "psd/ot/sorted_1d.hpp"

#include <algorithm>
#include <numeric>

#include "psd/core/error.hpp"

namespace psd::ot {

std::vector<Coupling1dEntry> sorted_coupling(const Vector& x, const Vector& a, const Vector& y, const Vector& b) {
  if (x.size() != a.size() || y.size() != b.size() || x.size() == 0 || y.size() == 0)
    throw InvalidArgument("sorted_coupling: values and weights must be non-empty and of equal sizes");
  std::vector<int> px(x.size()), py(y.size());
  std::iota(px.begin(), px.end(), 0);
  std::iota(py.begin(), py.end(), 0);
  std::stable_sort(px.begin(), px.end(), [&](int p, int q) { return x[p] < x[q]; });
  std::stable_sort(py.begin(), py.end(), [&](int p, int q) { return y[p] < y[q]; });
  const double scale = a.sum() / b.sum();
  std::vector<Coupling1dEntry> out;
  std::size_t s = 0, t = 0;
  double left_x = a[px[0]], left_y = b[py[0]] * scale;
  const std::size_t nx = px.size(), ny = py.size();
  while (true) {
    // one side always runs out exactly (mass equals one of the two remainders)
    const double mass = std::min(left_x, left_y);
    if (mass > 0) out.push_back({px[s], py[t], mass});
    left_x -= mass;
    left_y -= mass;
    if (left_x <= 0) {
      if (++s == nx) break;
      left_x = a[px[s]];
    }
    if (left_y <= 0) {
      if (++t == ny) break;
      left_y = b[py[t]] * scale;
    }
  }
  return out;
}

double sorted_hinge_ot(const Vector& x, const Vector& a, const Vector& y, const Vector& b) {
  double value = 0;
  for (const auto& e : sorted_coupling(x, a, y, b)) value += e.mass * std::max(x[e.i] - y[e.j], 0.0);
  return value;
}

}  // namespace psd::ot
