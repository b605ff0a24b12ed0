// libFuzzer target: reward-weight files (psd evaluate --weights, psd.evaluate
// weights=PATH). The input is split at its first NUL into the feature names
// the weights must cover (comma-separated) and the CSV. A file is refused
// with InputError naming it, or read into finite, non-negative rows over
// exactly those features.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fuzz_util.hpp"
#include "psd/io/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psd;
  if (size > 1 << 16) return 0;
  const auto [name_list, csv] = fuzz::split_at_nul(data, size);
  std::vector<std::string> names;
  std::stringstream s(name_list);
  for (std::string name; std::getline(s, name, ',');) names.push_back(name);
  if (names.empty() || names.size() > 16) return 0;
  const std::string path = fuzz::write_scratch("weights.csv", csv);
  fuzz::refusal_allowed([&] {
    const Matrix w = io::read_weights_csv(path, names);
    if (w.cols() != static_cast<Eigen::Index>(names.size())) throw std::logic_error("read_weights_csv: a column count other than the names'");
    for (Eigen::Index i = 0; i < w.size(); ++i)
      if (!std::isfinite(w.data()[i]) || w.data()[i] < 0) throw std::logic_error("read_weights_csv: a weight that is negative or not finite");
  });
  return 0;
}
