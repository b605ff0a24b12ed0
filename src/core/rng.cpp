#include "psd/core/rng.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <vector>

#include "psd/core/error.hpp"

namespace psd {

Rng Rng::child(std::uint64_t seed, std::uint64_t stream_id) {
  // splitmix64 of (seed, stream) so that neighbouring ids give unrelated streams
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream_id + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return Rng(z ^ (z >> 31));
}

std::string Rng::state() const {
  std::ostringstream out;
  out << engine_;
  return out.str();
}

void Rng::set_state(const std::string& text) {
  // checked here rather than trusted to operator>>: libstdc++ reads the
  // position without checking it, and a position past the state is undefined
  constexpr std::size_t kWords = std::mt19937_64::state_size;
  std::istringstream in(text);
  std::vector<std::uint64_t> words;
  for (std::string token; in >> token;) {
    if (token.empty() || token.size() > 20 || token.find_first_not_of("0123456789") != std::string::npos || words.size() > kWords)
      throw InvalidArgument("Rng::set_state: not a std::mt19937_64 state");
    errno = 0;
    const unsigned long long v = std::strtoull(token.c_str(), nullptr, 10);
    if (errno == ERANGE) throw InvalidArgument("Rng::set_state: not a std::mt19937_64 state");
    words.push_back(v);
  }
  if (words.size() != kWords + 1 || words.back() > kWords) throw InvalidArgument("Rng::set_state: not a std::mt19937_64 state");
  std::istringstream checked(text);
  std::mt19937_64 engine;
  checked >> engine;
  if (checked.fail()) throw InvalidArgument("Rng::set_state: not a std::mt19937_64 state");
  engine_ = engine;
}

double Rng::open_unit_interval(std::uint64_t engine_output) {
  // 53 high bits, shifted by half a step so that 0 never occurs; for the top
  // value (2^53 - 1/2) 2^-53 rounds to 1.0 (a tie, to even), so it is pinned
  // to 1 - 2^-53, the largest double below 1. Every other value is unchanged.
  const double u = (static_cast<double>(engine_output >> 11) + 0.5) * 0x1.0p-53;
  return u < 1.0 ? u : 0x1.fffffffffffffp-1;
}

std::uint64_t Rng::uniform_int(std::uint64_t n) {
  if (n == 0) throw InvalidArgument("uniform_int: n must be >= 1");
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
  std::uint64_t x = engine_();
  while (x >= limit) x = engine_();
  return x % n;
}

double Rng::normal() {
  const double u1 = uniform();
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

double Rng::exponential() { return -std::log(uniform()); }

Vector Rng::dirichlet_ones(int k) {
  if (k < 1) throw InvalidArgument("dirichlet_ones: k must be >= 1, got " + std::to_string(k));
  Vector x(k);
  for (int i = 0; i < k; ++i) x[i] = exponential();
  return x / x.sum();
}

}  // namespace psd
