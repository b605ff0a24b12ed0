#pragma once
// Shared tolerances and random instances for psd's tests.
#include <sys/resource.h>

#include <csignal>
#include <fstream>
#include <sstream>
#include <string>

#include "psd/core/rng.hpp"
#include "psd/core/sample_set.hpp"

namespace psd::test {

inline constexpr double kTight = 1e-10;  // exact algorithms vs each other
inline constexpr double kSolver = 1e-6;  // iterative solvers vs Clp

// n x k features with integer values in [0, levels) (ties are likely) and
// random positive weights (or uniform).
inline SampleSet random_set(Rng& rng, int n, int k, int levels, bool uniform = false) {
  Matrix f(n, k);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < k; ++c) f(i, c) = static_cast<double>(rng.uniform_int(static_cast<std::uint64_t>(levels)));
  Vector w(n);
  for (int i = 0; i < n; ++i) w[i] = uniform ? 1.0 : 0.2 + rng.uniform();
  return SampleSet(f, w);
}

inline Vector random_weights(Rng& rng, int n) {
  Vector w(n);
  for (int i = 0; i < n; ++i) w[i] = 0.1 + rng.uniform();
  return w / w.sum();
}

// The whole content of a text file ("" when it cannot be read).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// While alive, every write past `bytes` bytes of a file fails with EFBIG
// (RLIMIT_FSIZE, SIGXFSZ ignored): a disk that fills up in the middle of a file.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    previous_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit r = saved_;
    r.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &r);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit saved_{};
  void (*previous_)(int) = nullptr;
};

}  // namespace psd::test
