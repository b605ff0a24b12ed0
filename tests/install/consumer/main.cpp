// Matched subdominance (eq. 8) of a two-sample imitator against two
// demonstrations, by hand: the imitator's (1, 3) and (3, 1) each beat one
// demonstration by margin 1 in both cost features, so with beta = 1 the
// matched value is 0, and with the imitator swapped to (2, 4), (4, 2) it is
// 0.5 * (1 + 1) + 0.5 * (1 + 1) = 2 with alpha = (1, 1).
#include <cmath>
#include <cstdio>

#include "psd/dominance/match.hpp"

int main() {
  using psd::Matrix;
  Matrix demos(2, 2), good(2, 2), worse(2, 2);
  demos << 2, 4, 4, 2;
  good << 1, 3, 3, 1;
  worse << 2, 4, 4, 2;
  psd::dominance::MatchOptions options;  // exact, alpha all ones, cost sense
  options.margin = 1.0;
  const double zero = psd::dominance::match(psd::SampleSet(good), psd::SampleSet(demos), options).value;
  const double two = psd::dominance::match(psd::SampleSet(worse), psd::SampleSet(demos), options).value;
  std::printf("matched subdominance %g %g\n", zero, two);
  return std::abs(zero) < 1e-12 && std::abs(two - 2.0) < 1e-12 ? 0 : 1;
}
