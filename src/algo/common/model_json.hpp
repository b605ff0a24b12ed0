#pragma once
// Internal: reading psd's model files (policies, networks, mixtures).
#include <nlohmann/json.hpp>
#include <limits>
#include <string>

#include "psd/algo/common/mlp.hpp"
#include "psd/core/error.hpp"

namespace psd::algo {

// Whether j is an object whose "format" is the string `format` (never throws,
// whatever j holds).
inline bool has_format(const nlohmann::json& j, const std::string& format) {
  const auto it = j.is_object() ? j.find("format") : j.end();
  return it != j.end() && it->is_string() && it->get_ref<const std::string&>() == format;
}

// The integer at j, refused (InvalidArgument naming `what`) unless it is a
// JSON integer in [low, high]: nlohmann's get<int>() converts a float such as
// 1e300 with a cast whose overflow is undefined behaviour.
inline long long checked_integer(const nlohmann::json& j, const char* what, long long low, long long high) {
  long long v = 0;
  if (j.is_number_unsigned()) {
    const auto u = j.get<unsigned long long>();
    if (u > static_cast<unsigned long long>(high)) throw InvalidArgument(std::string(what) + " is out of range");
    v = static_cast<long long>(u);
  } else if (j.is_number_integer()) {
    v = j.get<long long>();
  } else {
    throw InvalidArgument(std::string(what) + " must be an integer");
  }
  if (v < low || v > high) throw InvalidArgument(std::string(what) + " is out of range");
  return v;
}

// The parsed model file `text`; InvalidArgument "<what> is not JSON: ..." or
// "<what>: unknown format (want <format>)" otherwise.
nlohmann::json parse_model_json(const std::string& text, const std::string& what, const std::string& format);

// {"format", "layer_sizes", "activation", "weights", "biases"} of dense layers with parameters `params`.
nlohmann::json layers_json(const std::string& format, const DenseLayers& layers, const float* params);

// The layers those keys describe ("activation" defaults to tanh), their
// parameters into `params` (resized to num_parameters()); InvalidArgument
// "<what>: ..." when a key is missing or a size is wrong.
DenseLayers read_layers(const nlohmann::json& j, const std::string& what, VectorF& params);

}  // namespace psd::algo
