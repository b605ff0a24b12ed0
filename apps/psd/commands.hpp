#pragma once
// Subcommands of the psd tool. Each add_* registers its options on the app
// and returns the function that runs it after parsing.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "psd/core/sample_set.hpp"
#include "psd/io/csv.hpp"
#include "psd/core/sense.hpp"
#include "psd/core/error.hpp"
#include "psd/env/environment.hpp"
#include "psd/experiments/run_config.hpp"

namespace psd::cli {

using Runner = std::function<int()>;

Runner add_evaluate(CLI::App& app);
Runner add_match(CLI::App& app);
Runner add_bound(CLI::App& app);
Runner add_certify(CLI::App& app);
Runner add_fit(CLI::App& app);
Runner add_reproduce(CLI::App& app);
Runner add_generate(CLI::App& app);
Runner add_study(CLI::App& app);
Runner add_rollout(CLI::App& app);
Runner add_train(CLI::App& app);
Runner add_aggregate(CLI::App& app);

// Shared helpers (common.cpp).
// Thrown for a bad option value; main prints it and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using io::SamplePair;  // io::read_sample_pair: the two files, the imitator aligned to the demos

// Parses "1,2.5,3" into numbers; `option` names the flag in error messages.
std::vector<double> parse_number_list(const std::string& text, const std::string& option);

// --alpha: empty text gives ones(k); otherwise the numbers as given (the
// library checks their count and sign, with the message psd.* gives too).
Vector parse_alpha(const std::string& text, int k);

// data/<name> next to the installed binary (../share/psd/data), in the
// source tree of this build, or empty when neither has a demos.csv.
std::string find_data_dir(const std::string& name);

// --env: a registered environment (experiments/registry.hpp) with its keyword
// options (--env-option's; empty: its defaults); a UsageError naming --env or
// --env-option and the environment's message otherwise.
std::unique_ptr<env::Environment> make_environment(const std::string& name,
                                                   const nlohmann::json& options = nlohmann::json::object());
// --env-option KEY=VALUE, repeatable: the environment's keyword options
// (Gymnasium's make(id, **kwargs)) set in `options`, a JSON object. VALUE is
// read as JSON when it is JSON (60, 0.5, true, "text") and as a string
// otherwise; a later KEY replaces an earlier one (and a --config's).
void add_env_option(CLI::App& app, nlohmann::json& options);
// --env's check: the name of a registered environment.
extern CLI::Validator kEnvironment;

// CLI11 validators with one-line messages ("must be > 0, got -1"); CLI11's
// own PositiveNumber prints the whole double range.
extern const CLI::Validator kPositive;     // a number > 0
extern const CLI::Validator kNonNegative;  // a number >= 0
// a number in [low, high] (or [low, high) when open_high)
CLI::Validator in_range(double low, double high, bool open_high = false);
// `old_name` kept for the scripts that use it: another spelling of the
// option `new_name` (added before, bound to the same variable), excluded with
// it, that prints "psd: warning: OLD is deprecated; use NEW" on stderr when
// given. Returns the option for its checks.
template <class T>
CLI::Option* add_deprecated_alias(CLI::App& app, const std::string& old_name, const std::string& new_name, T& variable) {
  CLI::Option* canonical = app.get_option(new_name);
  return app.add_option(old_name, variable, "Deprecated spelling of " + new_name)
      ->each([old_name, new_name](const std::string&) {
        std::cerr << "psd: warning: " << old_name << " is deprecated; use " << new_name << "\n";
      })
      ->excludes(canonical);
}

// A run's config.json (experiments/run_config.hpp) as the options of
// `command` ("reproduce pointbot", "train"; empty: any); InputError naming the
// file for another command's config.
nlohmann::json load_config(const std::string& path, const std::string& command);

// --config FILE, to be registered first so that CLI11 applies it before
// every other option: the file's options replace the defaults, the flags
// given beside it override the file; a bad file is CLI11's one-line error.
template <class Options>
void add_config_option(CLI::App& app, Options& o, const std::string& command, const std::string& help) {
  app.add_option_function<std::string>(
         "--config",
         [&o, command](const std::string& path) {
           try {
             o = experiments::options_from_json(load_config(path, command)["options"], o);
           } catch (const InputError& e) {
             throw CLI::ValidationError("--config", e.what());
           } catch (const InvalidArgument& e) {
             throw CLI::ValidationError("--config", path + ": " + e.what());
           }
         },
         help)
      ->check(CLI::ExistingFile);
}

// A validator from a library parser: `parse` throws InvalidArgument, whose
// message becomes the option's (CLI11 prefixes the flag).
CLI::Validator library_check(const std::string& name, std::function<void(const std::string&)> parse);

}  // namespace psd::cli
