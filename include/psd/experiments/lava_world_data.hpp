#pragma once
// The Lava World candidate and demonstration sets of Section 4.2.
#include <string>

#include "psd/core/sample_set.hpp"
#include "psd/env/grid_world.hpp"

namespace psd::experiments {

struct LavaWorldData {
  SampleSet candidates;  // on or near the Pareto frontier; id = a representative action sequence
  SampleSet demos;       // less optimal trajectories; id = a representative action sequence
};

// Splits the distinct feature vectors of the goal-reaching trajectories by
// their distance to the Pareto frontier: d(f) = min over frontier points
// p <= f of sum_k (f_k - p_k), the number of extra white or red steps over
// the closest frontier trajectory it is dominated by. Candidates: d <= near.
// Demonstrations: the num_demos vectors with d > near closest to the frontier
// (ties: fewer red, then fewer white). Throws if fewer than num_demos exist.
LavaWorldData make_lava_world_data(const env::GridWorld& world, int near = 1, int num_demos = 24);

// Writes candidates.csv and demos.csv into `dir` (created if missing).
void write_lava_world_data(const LavaWorldData& data, const std::string& dir);

}  // namespace psd::experiments
