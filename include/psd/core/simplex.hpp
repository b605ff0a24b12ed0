#pragma once
// Euclidean projection onto a scaled probability simplex.
#include <vector>

namespace psd {

// out = argmin_{x >= 0, sum x = mass} ||x - v||^2 (sort-based, exact; O(n log n)).
// `scratch` is reused between calls to avoid allocations.
void project_to_simplex(const double* v, int n, double mass, double* out, std::vector<double>& scratch);

}  // namespace psd
