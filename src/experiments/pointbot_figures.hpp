#pragma once
// Internal: Figures 8, 11 and 12 of `psd reproduce pointbot`.
#include <string>
#include <vector>

#include "psd/env/point_bot.hpp"
#include "psd/experiments/policy_experiment.hpp"

namespace psd::experiments {

// Figures 8, 11 and 12; returns the files written.
std::vector<std::string> write_pointbot_figures(const std::string& dir, const env::PointBot& bot, const Demonstrations& demos,
                                                const Demonstrations& noisy, const PolicyExperimentRollouts& rollouts);

}  // namespace psd::experiments
