#pragma once
// Internal to stochastic.cpp, declared here for its test: the rewards
// sign * theta.f of a sample set with their probabilities, sorted ascending.
#include <cstdint>
#include <utility>
#include <vector>

#include "psd/core/sample_set.hpp"

namespace psd::dominance::detail {

using Atom = std::pair<double, double>;  // (reward, probability)

// Up to 2^kMaxIndexBits rows sort integer keys with the row index in the low bits.
inline constexpr int kMaxIndexBits = 20;

// Order-preserving map of a double to an unsigned integer.
std::uint64_t sortable_bits(double x);

// out: the N (reward, probability) pairs in ascending reward order; keys and
// scores are scratch buffers reused across calls.
void sorted_rewards(const SampleSet& set, const Vector& theta, double sign, std::vector<Atom>& out,
                    std::vector<std::uint64_t>& keys, Vector& scores);

}  // namespace psd::dominance::detail
