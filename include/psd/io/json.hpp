#pragma once
// JSON renderings of psd's result structs (nlohmann::json).
#include <nlohmann/json.hpp>

#include "psd/dominance/evaluation.hpp"

namespace psd::io {

// The `psd evaluate --json` document; its keys are a public contract
// (README, docs/math.md).
nlohmann::json to_json(const dominance::EvaluationReport& report);

}  // namespace psd::io
