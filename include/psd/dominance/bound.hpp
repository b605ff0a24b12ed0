#pragma once
// The generalisation guarantee of Theorem 3.8 (multivariate DKW inequality):
// with N IID demonstrations and K features, PSD over the epsilon-shifted
// empirical distribution gives PSD over the population with probability at
// least 1 - N K exp(-2 N epsilon^2).
#include <optional>

namespace psd::dominance {

// 1 - N K exp(-2 N epsilon^2), clamped to [0, 1]. N >= 1, K >= 1, epsilon > 0.
double generalization_confidence(long n, long k, double epsilon);

// The smallest epsilon whose confidence is at least `confidence` in (0, 1):
// sqrt(ln(N K / (1 - confidence)) / (2 N)).
double generalization_epsilon(long n, long k, double confidence);

// The pair (epsilon, confidence) from exactly one of them, what `psd bound`,
// `psd certify` and their Python twins take: the other by the two functions
// above. InvalidArgument "give exactly one of epsilon and confidence" when
// both or neither are given, and their range errors.
struct EpsilonConfidence {
  double epsilon = 0, confidence = 0;
};
EpsilonConfidence epsilon_and_confidence(long n, long k, std::optional<double> epsilon, std::optional<double> confidence);

}  // namespace psd::dominance
