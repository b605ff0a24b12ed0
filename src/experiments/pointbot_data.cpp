#include "psd/experiments/pointbot_data.hpp"

#include "psd/env/pointbot_demonstrator.hpp"

namespace psd::experiments {

Demonstrations make_pointbot_demos(const env::PointBot& bot, std::uint64_t seed, bool noisy) {
  Demonstrations out;
  int index = 0;
  for (auto& d : env::pointbot_demonstrations(bot, seed, noisy)) {
    out.ids.push_back(d.route + "-" + std::to_string(index++));
    out.labels.push_back(d.label);
    out.trajectories.push_back(std::move(d.trajectory));
  }
  return out;
}

}  // namespace psd::experiments
