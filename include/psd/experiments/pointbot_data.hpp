#pragma once
// The Point Bot demonstrations of `psd reproduce pointbot` (data/pointbot/):
// the scripted demonstrator's routes (env::pointbot_demonstrations), labelled
// by mode (avoid | oblivious), stored with write_demonstrations().
#include <cstdint>

#include "psd/env/point_bot.hpp"
#include "psd/experiments/demonstrations.hpp"

namespace psd::experiments {

// The seeds of the shipped sets: training (demos, demos_noisy) and the
// withheld evaluation set (demos_withheld), the same generator.
inline constexpr std::uint64_t kPointBotTrainingSeed = 7, kPointBotWithheldSeed = 8;

// The scripted demonstrations for a seed; noisy: the noisier demonstrator of Figure 12.
Demonstrations make_pointbot_demos(const env::PointBot& bot, std::uint64_t seed, bool noisy);

}  // namespace psd::experiments
