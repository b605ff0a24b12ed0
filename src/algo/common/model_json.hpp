#pragma once
// Internal: reading psd's model files (policies, networks, mixtures).
#include <nlohmann/json.hpp>
#include <string>

#include "psd/algo/common/mlp.hpp"

namespace psd::algo {

// Whether j is an object whose "format" is the string `format` (never throws,
// whatever j holds).
inline bool has_format(const nlohmann::json& j, const std::string& format) {
  const auto it = j.is_object() ? j.find("format") : j.end();
  return it != j.end() && it->is_string() && it->get_ref<const std::string&>() == format;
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
