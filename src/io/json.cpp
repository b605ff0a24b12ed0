#include "psd/io/json.hpp"

namespace psd::io {

namespace {
std::vector<double> to_vector(const Vector& v) { return {v.data(), v.data() + v.size()}; }

nlohmann::json risk_json(const dominance::RiskProfile& p) {
  return {{"mean", p.mean}, {"var", p.var}, {"cvar", p.cvar}, {"rvar", p.rvar}};
}
}  // namespace

nlohmann::json to_json(const dominance::EvaluationReport& r) {
  nlohmann::json j;
  j["n_demos"] = r.n_demos;
  j["n_imitator"] = r.n_imitator;
  j["features"] = r.features;
  j["sense"] = to_string(r.sense);
  j["pareto"] = {{"min", r.pareto.min}, {"avg", r.pareto.avg}, {"max", r.pareto.max},
                 {"per_demo", to_vector(r.pareto.per_demo)}};
  j["stochastic_dominance"] = {
      {"n_weights", r.stochastic.num_weights}, {"rate", r.stochastic.rate}, {"strict_rate", r.stochastic.strict_rate}};
  j["matched_subdominance"] = {{"alpha", to_vector(r.alpha)}, {"margin", r.margin}, {"value", r.matched_subdominance}};
  j["pluralistic_subdominance"] = {{"lower", r.pss.lower}, {"upper", r.pss.upper},  {"theta", to_vector(r.pss.theta)},
                                   {"exact", r.pss.exact}, {"method", r.pss.method}, {"nodes", r.pss.nodes}};
  j["levels"] = r.levels;
  if (!r.per_weight.empty()) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& w : r.per_weight)
      rows.push_back({{"theta", to_vector(w.theta)},
                      {"dominates", w.dominance.weak},
                      {"strict", w.dominance.strict},
                      {"imitator", risk_json(w.imitator)},
                      {"demos", risk_json(w.demos)}});
    j["per_weight"] = rows;
  }
  return j;
}

nlohmann::json to_json(const dominance::GeneralizationCertificate& r) {
  return {{"epsilon", r.epsilon},
          {"confidence", r.confidence},
          {"n_demos", r.n_demos},
          {"k", r.k},
          {"certified", r.certified},
          {"matched_value", r.matched_value},
          {"unrealizable_mass", r.unrealizable_mass},
          {"extra_shift", r.extra_shift},
          {"support_points", r.support_points},
          {"worst_case_demo", r.worst_case_demo},
          {"grid_points", r.grid_points},
          {"sense", to_string(r.sense)}};
}

}  // namespace psd::io
