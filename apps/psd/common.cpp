#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>

#include "commands.hpp"
#include "psd/env/point_bot.hpp"
#ifdef PSD_WITH_REACHER
#include "psd/env/reacher.hpp"
#endif
#include "psd/core/error.hpp"
#include "psd/io/csv.hpp"

#ifndef PSD_SOURCE_DATA_DIR
#define PSD_SOURCE_DATA_DIR ""
#endif

namespace psd::cli {

// data/<name> next to the installed binary (../share/psd/data), in the source
// tree of this build, or empty when neither exists (the caller regenerates)
std::string find_data_dir(const std::string& name) {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::vector<std::filesystem::path> places;
  if (!ec) {
    places.push_back(exe.parent_path() / ".." / "share" / "psd" / "data" / name);
    places.push_back(exe.parent_path() / ".." / ".." / "data" / name);
  }
  if (std::string(PSD_SOURCE_DATA_DIR).size()) places.push_back(std::filesystem::path(PSD_SOURCE_DATA_DIR) / name);
  for (const auto& p : places)
    if (std::filesystem::exists(p / "demos.csv", ec)) return std::filesystem::weakly_canonical(p, ec).string();
  return "";
}

SamplePair read_sample_pair(const std::string& demos_path, const std::string& imitator_path) {
  SampleSet demos = io::read_sample_set_csv(demos_path);
  SampleSet imitator = io::read_sample_set_csv(imitator_path);
  auto sorted = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  if (sorted(demos.names()) != sorted(imitator.names())) {
    std::string d, i;
    for (const auto& s : demos.names()) d += (d.empty() ? "" : ",") + s;
    for (const auto& s : imitator.names()) i += (i.empty() ? "" : ",") + s;
    throw InputError(imitator_path, 1, 0, "feature columns [" + i + "] differ from " + demos_path + "'s [" + d + "]");
  }
  imitator = imitator.reordered(demos.names());
  return {std::move(demos), std::move(imitator)};
}

std::vector<double> parse_number_list(const std::string& text, const std::string& option) {
  std::vector<double> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find(',', pos), text.size());
    const std::string item = text.substr(pos, end - pos);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || ptr != item.data() + item.size() || !std::isfinite(v))
      throw UsageError(option + ": '" + item + "' is not a finite number (expected a comma-separated list)");
    out.push_back(v);
    pos = end + 1;
  }
  return out;
}

Vector parse_alpha(const std::string& text, int k) {
  if (text.empty()) return Vector::Ones(k);
  const auto values = parse_number_list(text, "--alpha");
  if (static_cast<int>(values.size()) != k)
    throw UsageError("--alpha: expected " + std::to_string(k) + " values (one per feature), got " +
                     std::to_string(values.size()));
  for (double v : values)
    if (!(v > 0)) throw UsageError("--alpha: every entry must be > 0 (Theorem 3.6 needs alpha > 0)");
  return Eigen::Map<const Vector>(values.data(), k);
}

Sense parse_sense_option(const std::string& text) {
  try {
    return parse_sense(text);
  } catch (const InvalidArgument& e) {
    throw UsageError(std::string("--sense: ") + e.what());
  }
}

namespace {
// the number in text, or an error message
std::string check_number(const std::string& text, const std::function<bool(double)>& ok, const std::string& want) {
  double v = 0;
  try {
    std::size_t used = 0;
    v = std::stod(text, &used);
    if (used != text.size()) return "must be a number, got " + text;
  } catch (const std::exception&) {
    return "must be a number, got " + text;
  }
  return ok(v) ? std::string() : "must be " + want + ", got " + text;
}
}  // namespace

const CLI::Validator kPositive(
    [](std::string& t) { return check_number(t, [](double v) { return v > 0; }, "> 0"); }, "POSITIVE");
const CLI::Validator kNonNegative(
    [](std::string& t) { return check_number(t, [](double v) { return v >= 0; }, ">= 0"); }, "NONNEGATIVE");

CLI::Validator in_range(double low, double high, bool open_high) {
  const std::string want = fmt::format("in [{}, {}{}", low, high, open_high ? ")" : "]");
  return CLI::Validator(
      [=](std::string& t) {
        return check_number(t, [=](double v) { return v >= low && (open_high ? v < high : v <= high); }, want);
      },
      want);
}

std::unique_ptr<env::Environment> make_environment(const std::string& name) {
  if (name == "pointbot") return std::make_unique<env::PointBot>();
#ifdef PSD_WITH_REACHER
  if (name == "reacher") return std::make_unique<env::Reacher>();
#endif
  throw UsageError("--env " + name + ": this psd was built without MuJoCo (install libmujoco-dev)");
}

}  // namespace psd::cli
