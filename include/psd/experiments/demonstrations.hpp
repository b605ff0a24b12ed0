#pragma once
// The demonstration sets of the policy-model experiments (Point Bot,
// Reacher), in one pair of CSV files per set:
//   <dir>/<stem>.csv        id, label, then the environment's features f(xi)
//   <dir>/<stem>_steps.csv  demo, t, o0..o{n-1}, a0..a{m-1}[, x, y]
// with one row per step: the observation the action saw, the action, and the
// position before the action when the environment reports positions. A
// demonstration shorter than the environment's step limit terminated.
#include <string>
#include <vector>

#include "psd/env/trajectory.hpp"

namespace psd::experiments {

struct Demonstrations {
  std::vector<env::Trajectory> trajectories;
  std::vector<std::string> ids, labels;  // label: the demonstrated mode
  std::vector<std::string> files;        // the files read (read_demonstrations); empty for sets made in memory
};

void write_demonstrations(const Demonstrations& demos, const env::Environment& env, const std::string& dir,
                          const std::string& stem);
// InputError naming the file, line and column for a malformed or inconsistent pair.
Demonstrations read_demonstrations(const env::Environment& env, const std::string& dir, const std::string& stem);

}  // namespace psd::experiments
