#pragma once
// Transport plans to files: CSV rows i,j,mass or numpy's .npy, from a
// dominance::match result (what `psd match --out` writes).
#include <cstddef>
#include <optional>
#include <string>

#include "psd/dominance/match.hpp"

namespace psd::io {

struct PlanFileOptions {
  // Regularised plans are dense: their entries below threshold x the plan's
  // total mass are dropped (the report says how much mass that is); nullopt:
  // 1e-12. Exact plans keep every non-zero entry (they have at most
  // N + M - 1). Must be in [0, 1).
  std::optional<double> threshold;
  // .npy only: the whole N x M array instead of (entries x 3) rows
  // i, j, mass (a regularised plan is then written untouched)
  bool dense = false;
  // InvalidArgument naming the option: path neither .csv nor .npy, threshold
  // outside [0, 1) or given for the exact solver, dense without .npy
  void validate(const std::string& path, dominance::MatchSolver solver) const;
};

struct PlanFileReport {
  std::size_t entries = 0;   // rows written (dense: N x M)
  double dropped_mass = 0;   // the total mass of the entries left out
};

// Writes result's plan to `path` by its extension: ".csv" rows i,j,mass
// (0-based indices, shortest round-trip numbers, increasing (i, j)); ".npy"
// numpy's format 1.0, little-endian float64, row-major: (entries x 3) or,
// with dense, N x M. The file whole or not at all (write_file_atomic);
// InvalidArgument for another extension. O(N M) for a regularised plan,
// O(entries) for an exact one (dense: O(N M)).
PlanFileReport write_plan(const std::string& path, const dominance::MatchResult& result, const PlanFileOptions& options = {});

}  // namespace psd::io
