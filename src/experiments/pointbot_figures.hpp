#pragma once
// Internal: Figures 8 and 12 and the training curves of `psd reproduce pointbot`.
#include <string>
#include <vector>

#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/experiments/pointbot_data.hpp"

namespace psd::experiments {

std::vector<std::string> write_pointbot_figures(const std::string& dir, const env::PointBot& bot, const PointBotDemos& demos,
                                                const PointBotDemos& noisy, const std::vector<algo::Trajectory>& bc,
                                                const std::vector<algo::Trajectory>& psd,
                                                const std::vector<algo::Trajectory>& psd_alpha,
                                                const std::vector<algo::Trajectory>& bc_noisy,
                                                const std::vector<algo::Trajectory>& psd_noisy,
                                                const std::vector<algo::Trajectory>& subdominance,
                                                const std::vector<const std::vector<algo::IterationLog>*>& logs);

}  // namespace psd::experiments
