// libFuzzer target: the CSV reader and the evaluate pipeline on arbitrary bytes.
// The input is split at its first '\0' (or the middle, when there is none)
// into a demonstrations file and an imitator file; both are parsed, and when
// they parse, the imitator is aligned to the demonstrations by name and
// `psd evaluate`'s pipeline runs on them with small budgets. Bad input must
// be an InputError or InvalidArgument; any other exception, a crash or a
// sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "psd/core/error.hpp"
#include "psd/dominance/evaluation.hpp"
#include "psd/io/csv.hpp"

namespace {
constexpr int kMaxRows = 48;  // keeps one run in milliseconds: evaluate is O(N M) and more
constexpr int kMaxFeatures = 4;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = bytes.find('\0');
  const std::size_t split = cut == std::string::npos ? bytes.size() / 2 : cut;
  const std::string demos_text = bytes.substr(0, split);
  const std::string imitator_text = bytes.substr(cut == std::string::npos ? split : split + 1);
  try {
    const psd::SampleSet demos = psd::io::parse_sample_set_csv(demos_text, "demos.csv");
    psd::SampleSet imitator = psd::io::parse_sample_set_csv(imitator_text, "imitator.csv");
    if (demos.size() > kMaxRows || imitator.size() > kMaxRows || demos.num_features() > kMaxFeatures) return 0;
    imitator = imitator.reordered(demos.names());
    psd::dominance::EvaluateOptions options;
    options.random_weights = 16;
    options.jobs = 1;
    options.pss.max_nodes = 8;
    options.pss.random_starts = 4;
    options.margin = 0.25;
    (void)psd::dominance::evaluate(imitator, demos, options);
  } catch (const psd::InputError&) {
  } catch (const psd::InvalidArgument&) {
  }
  return 0;
}
