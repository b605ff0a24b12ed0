#pragma once
// Whether a feature is a cost (lower is better) or a reward (higher is better).
// Every dominance function takes a Sense; nothing assumes one silently.
#include <string>
#include <string_view>

namespace psd {

enum class Sense { kCost, kReward };

std::string to_string(Sense sense);
// Parses "cost" or "reward"; throws InvalidArgument otherwise.
Sense parse_sense(std::string_view text);

// +1 for reward, -1 for cost: multiplying a feature by it turns "lower is
// better" into "higher is better", so one code path serves both senses.
inline double reward_sign(Sense sense) { return sense == Sense::kReward ? 1.0 : -1.0; }

}  // namespace psd
