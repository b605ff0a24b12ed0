#pragma once
// psd's random numbers: std::mt19937_64 (bit-for-bit fixed by the standard)
// with psd's own transforms, so a seed gives the same numbers with any
// standard library. No global state: every randomized function takes an Rng&.
#include <cstdint>
#include <random>
#include <string>

#include "psd/core/types.hpp"

namespace psd {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  // A child stream for worker/env `stream_id`, independent of thread order.
  static Rng child(std::uint64_t seed, std::uint64_t stream_id);

  std::uint64_t next_u64() { return engine_(); }
  // The engine's whole state as text (std::mt19937_64's stream format: 313
  // decimal numbers), for checkpoints; set_state(state()) continues the
  // stream exactly where it was. set_state throws InvalidArgument on text
  // that is not such a state and then leaves this Rng unchanged.
  std::string state() const;
  void set_state(const std::string& text);
  // Uniform on the open interval (0, 1), 53 random bits.
  double uniform() { return open_unit_interval(engine_()); }
  // What uniform() makes of one engine output: (bits >> 11) + 1/2 steps of
  // 2^-53, which is never 0 and, for the top 53-bit value, is rounded to the
  // largest double below 1 instead of to 1.
  static double open_unit_interval(std::uint64_t engine_output);
  // Uniform integer in [0, n), n >= 1 (rejection sampling, unbiased).
  std::uint64_t uniform_int(std::uint64_t n);
  // Standard normal (Box-Muller on uniform()).
  double normal();
  // Exponential(1).
  double exponential();
  // A point drawn uniformly from the probability simplex of dimension k,
  // i.e. Dirichlet(1, ..., 1): normalised Exponential(1) draws.
  Vector dirichlet_ones(int k);

 private:
  std::mt19937_64 engine_;
};

}  // namespace psd
