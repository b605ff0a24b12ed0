#pragma once
// One progress line on standard error: rewritten in place on a terminal,
// plain lines (at most one per `min_interval` seconds) otherwise.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace psd::cli {

class ProgressLine {
 public:
  explicit ProgressLine(std::string label, double delay = 0.0, double min_interval = 2.0)
      : label_(std::move(label)), delay_(delay), min_interval_(min_interval), tty_(::isatty(STDERR_FILENO) != 0),
        start_(std::chrono::steady_clock::now()) {}
  ~ProgressLine() { finish(); }

  // done of total units; `detail` is appended (e.g. the current objective).
  // eta_seconds < 0: estimated from the whole line's elapsed time and done / total.
  void update(long done, long total, const std::string& detail = "", double eta_seconds = -1) {
    const double elapsed = seconds();
    if (elapsed < delay_) return;
    if (!tty_ && done < total && elapsed - last_print_ < min_interval_) return;
    last_print_ = elapsed;
    const double eta = eta_seconds >= 0 ? eta_seconds
                       : done > 0       ? elapsed / static_cast<double>(done) * static_cast<double>(total - done)
                                        : 0.0;
    std::fprintf(stderr, "%s%s: %ld/%ld%s%s  elapsed %.1fs  ETA %.1fs%s", tty_ ? "\r\033[K" : "", label_.c_str(), done,
                 total, detail.empty() ? "" : "  ", detail.c_str(), elapsed, eta, tty_ ? "" : "\n");
    std::fflush(stderr);
    printed_ = true;
  }
  void finish() {
    if (printed_ && tty_) std::fprintf(stderr, "\n");
    printed_ = false;
  }
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::string label_;
  double delay_, min_interval_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  double last_print_ = -1e9;
  bool printed_ = false;
};

}  // namespace psd::cli
