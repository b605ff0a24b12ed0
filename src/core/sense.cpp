#include "psd/core/sense.hpp"

#include "psd/core/error.hpp"

namespace psd {

std::string to_string(Sense sense) { return sense == Sense::kCost ? "cost" : "reward"; }

Sense parse_sense(std::string_view text) {
  if (text == "cost") return Sense::kCost;
  if (text == "reward") return Sense::kReward;
  throw InvalidArgument("sense must be 'cost' or 'reward', got '" + std::string(text) + "'");
}

}  // namespace psd
