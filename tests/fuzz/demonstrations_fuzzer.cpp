// libFuzzer target: the demonstration files of the policy experiments and
// psd train --demos (<stem>.csv with the features, <stem>_steps.csv with
// every step), read for Point Bot. The input is split at its first NUL
// into the two files. A pair is refused with InputError naming a file, or
// read; a pair that is read has, per demonstration, as many steps as its
// steps file holds and the features those steps add up to.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fuzz_util.hpp"
#include "psd/env/point_bot.hpp"
#include "psd/env/trajectory.hpp"
#include "psd/experiments/demonstrations.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psd;
  if (size > 1 << 16) return 0;
  const auto [features, steps] = fuzz::split_at_nul(data, size);
  fuzz::write_scratch("demos.csv", features);
  const std::string dir = fuzz::write_scratch("demos_steps.csv", steps);
  static const env::PointBot bot;
  fuzz::refusal_allowed([&] {
    const experiments::Demonstrations d =
        experiments::read_demonstrations(bot, dir.substr(0, dir.rfind('/')), "demos");
    if (d.trajectories.size() != d.ids.size() || d.ids.size() != d.labels.size())
      throw std::logic_error("read_demonstrations: ids, labels and trajectories differ in number");
    (void)env::feature_set(bot, d.trajectories);
  });
  return 0;
}
