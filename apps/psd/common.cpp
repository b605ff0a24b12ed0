#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>

#include "commands.hpp"
#include "psd/core/error.hpp"
#include "psd/experiments/registry.hpp"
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
  return Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
}

CLI::Validator library_check(const std::string& name, std::function<void(const std::string&)> parse) {
  return CLI::Validator(
      [parse = std::move(parse)](std::string& text) {
        try {
          parse(text);
        } catch (const InvalidArgument& e) {
          return std::string(e.what());
        }
        return std::string();
      },
      name);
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

nlohmann::json load_config(const std::string& path, const std::string& command) {
  const nlohmann::json c = experiments::read_run_config(path);
  const std::string has = c["command"].get<std::string>();
  if (!command.empty() && has != command) throw InputError(path, 0, 0, "the config of '" + has + "', not of '" + command + "'");
  return c;
}

std::unique_ptr<env::Environment> make_environment(const std::string& name, const nlohmann::json& options) {
  try {
    return experiments::make_environment(name, options);
  } catch (const InvalidArgument& e) {
    // --env is checked when it is parsed, so a refusal with options is theirs
    throw UsageError(std::string(options.empty() ? "--env: " : "--env-option: ") + e.what());
  }
}

void add_env_option(CLI::App& app, nlohmann::json& options) {
  app.add_option_function<std::vector<std::string>>(
         "--env-option",
         [&options](const std::vector<std::string>& pairs) {
           for (const std::string& pair : pairs) {
             const std::size_t eq = pair.find('=');
             if (eq == std::string::npos || eq == 0)
               throw CLI::ValidationError("--env-option", "expected KEY=VALUE (layout=60), got '" + pair + "'");
             const std::string value = pair.substr(eq + 1);
             nlohmann::json parsed = nlohmann::json::parse(value, nullptr, false);
             options[pair.substr(0, eq)] = parsed.is_discarded() ? nlohmann::json(value) : parsed;
           }
         },
         "The environment's keyword option KEY=VALUE, repeatable (reacher: layout=60, the targets at +-60 degrees of "
         "the headline data, data/reacher/paper_like; docs/environments.md)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
}

CLI::Validator kEnvironment(
    [](std::string& name) {
      const std::vector<std::string> ids = experiments::environment_ids();
      if (std::find(ids.begin(), ids.end(), name) != ids.end()) return std::string();
      return fmt::format("no environment '{}' (registered: {})", name, fmt::join(ids, ", "));
    },
    "ENV");

}  // namespace psd::cli
