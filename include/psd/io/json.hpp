#pragma once
// JSON renderings of psd's result structs (nlohmann::json).
#include <nlohmann/json.hpp>

#include "psd/dominance/certificate.hpp"
#include "psd/dominance/evaluation.hpp"

namespace psd::io {

// The `psd evaluate --json` document; its keys are a public contract
// (README, docs/math.md).
nlohmann::json to_json(const dominance::EvaluationReport& report);

// The `psd certify --json` document (Theorem 3.8; keys in docs/math.md).
nlohmann::json to_json(const dominance::GeneralizationCertificate& certificate);

}  // namespace psd::io
