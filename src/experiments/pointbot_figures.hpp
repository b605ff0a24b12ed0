#pragma once
// Internal: Figures 8, 11 and 12 and the training curves of `psd reproduce pointbot`.
#include <string>
#include <vector>

#include "psd/algo/psd_policy_gradient.hpp"
#include "psd/experiments/pointbot_data.hpp"
#include "psd/plot/figure.hpp"
#include "policy_tables.hpp"

namespace psd::experiments {

// The evaluation rollouts of each learner, and of BC and PSD trained on the noisy demonstrations.
struct PointBotRollouts {
  LearnerRollouts learners;
  std::vector<algo::Trajectory> bc_noisy, psd_noisy;
};

// Figures 8, 11 and 12 and the training curves; returns the files written.
std::vector<std::string> write_pointbot_figures(const std::string& dir, const env::PointBot& bot, const PointBotDemos& demos,
                                                const PointBotDemos& noisy, const PointBotRollouts& rollouts,
                                                const std::vector<plot::Panel>& curves);

}  // namespace psd::experiments
