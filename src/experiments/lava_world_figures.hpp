#pragma once
// Internal: Figures 3/4, 5 and 6 of `psd reproduce lava-world`.
#include <string>
#include <vector>

#include "psd/algo/fully_realizable_psd.hpp"
#include "psd/env/grid_world.hpp"

namespace psd::experiments {

// Writes figure4 (layout, training matching of eq. 9, test matching of eq. 8),
// figure5 (cost CDFs of `curves` for three reward weights) and figure6 (rate
// vs training size) as PNG and SVG into dir; returns the paths written.
std::vector<std::string> write_lava_world_figures(
    const std::string& dir, const env::GridWorld& world, const SampleSet& train, const SampleSet& test,
    const algo::FullyRealizableResult& psd, const Matrix& test_plan, const std::vector<SampleSet>& curves,
    const std::vector<std::string>& curve_names, const std::vector<std::string>& methods,
    const std::vector<int>& sizes, const std::vector<std::vector<double>>& rate_mean,
    const std::vector<std::vector<double>>& rate_stderr);

}  // namespace psd::experiments
