// Transport plans to CSV and .npy files.
#include "psd/io/plan.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "psd/core/error.hpp"
#include "psd/core/file.hpp"

namespace psd::io {

namespace {

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// numpy's .npy header, version 1.0: magic, length, a dict padded so that
// the data starts at a multiple of 64 bytes
std::string npy_header(std::size_t rows, std::size_t cols) {
  static_assert(std::endian::native == std::endian::little, "the .npy writer assumes a little-endian machine");
  std::string dict = fmt::format("{{'descr': '<f8', 'fortran_order': False, 'shape': ({}, {}), }}", rows, cols);
  const std::size_t unpadded = 10 + dict.size() + 1;  // magic (6), version (2), length (2), dict, '\n'
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  std::string h("\x93NUMPY\x01\x00", 8);
  const auto len = static_cast<std::uint16_t>(dict.size());
  h += static_cast<char>(len & 0xff);
  h += static_cast<char>(len >> 8);
  return h + dict;
}

void append_doubles(std::string& out, const double* values, std::size_t count) {
  const std::size_t at = out.size();
  out.resize(at + count * sizeof(double));
  std::memcpy(out.data() + at, values, count * sizeof(double));
}

}  // namespace

void PlanFileOptions::validate(const std::string& path, dominance::MatchSolver solver) const {
  const bool npy = ends_with(path, ".npy");
  if (!npy && !ends_with(path, ".csv")) throw InvalidArgument("out " + path + ": expected a .csv or .npy file");
  if (threshold && !(*threshold >= 0 && *threshold < 1))
    throw InvalidArgument(fmt::format("threshold must be in [0, 1), got {}", *threshold));
  if (threshold && solver == dominance::MatchSolver::kExact)
    throw InvalidArgument("threshold: the exact plan keeps all its (at most N + M - 1) entries; the threshold is for the "
                          "regularised solvers");
  if (dense && !npy) throw InvalidArgument("dense: only for a .npy plan");
}

PlanFileReport write_plan(const std::string& path, const dominance::MatchResult& result, const PlanFileOptions& options) {
  options.validate(path, result.solver);
  const bool npy = ends_with(path, ".npy");
  PlanFileReport report;
  std::string out;
  if (npy && options.dense) {
    // the whole array; an exact plan scattered into its N x M zeros
    const Matrix dense = result.plan.dense();
    const auto rows = static_cast<std::size_t>(dense.rows()), cols = static_cast<std::size_t>(dense.cols());
    out = npy_header(rows, cols);
    out.reserve(out.size() + rows * cols * sizeof(double));
    for (Eigen::Index i = 0; i < dense.rows(); ++i)
      for (Eigen::Index j = 0; j < dense.cols(); ++j) append_doubles(out, &dense(i, j), 1);
    report.entries = rows * cols;
    write_file_atomic(path, out);
    return report;
  }
  // the entries kept, in increasing (i, j) order
  std::vector<int> rows, cols;
  std::vector<double> mass;
  if (result.plan.is_sparse()) {
    const dominance::SparsePlan entries = result.plan.entries();
    rows = entries.rows;
    cols = entries.cols;
    mass = entries.mass;
  } else {
    const Matrix& p = result.plan.dense_storage();
    const double cut = options.threshold.value_or(1e-12) * p.sum();
    const Eigen::Index kept = (p.array() > 0 && p.array() >= cut).count();
    rows.reserve(static_cast<std::size_t>(kept));
    cols.reserve(static_cast<std::size_t>(kept));
    mass.reserve(static_cast<std::size_t>(kept));
    for (Eigen::Index i = 0; i < p.rows(); ++i)
      for (Eigen::Index j = 0; j < p.cols(); ++j) {
        const double m = p(i, j);
        if (m > 0 && m >= cut) {
          rows.push_back(static_cast<int>(i));
          cols.push_back(static_cast<int>(j));
          mass.push_back(m);
        } else {
          report.dropped_mass += m;
        }
      }
  }
  report.entries = mass.size();
  if (npy) {
    out = npy_header(mass.size(), 3);
    out.reserve(out.size() + mass.size() * 3 * sizeof(double));
    for (std::size_t e = 0; e < mass.size(); ++e) {
      const double row[3] = {static_cast<double>(rows[e]), static_cast<double>(cols[e]), mass[e]};
      append_doubles(out, row, 3);
    }
  } else {
    fmt::memory_buffer buffer;
    buffer.reserve(mass.size() * 32 + 16);
    fmt::format_to(fmt::appender(buffer), "i,j,mass\n");
    for (std::size_t e = 0; e < mass.size(); ++e) fmt::format_to(fmt::appender(buffer), "{},{},{}\n", rows[e], cols[e], mass[e]);
    write_file_atomic(path, std::string_view(buffer.data(), buffer.size()));
    return report;
  }
  write_file_atomic(path, out);
  return report;
}

}  // namespace psd::io
