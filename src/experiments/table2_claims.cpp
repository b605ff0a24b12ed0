#include "psd/experiments/table2_claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "psd/core/error.hpp"

namespace psd::experiments {

const char* to_string(Learner learner) {
  switch (learner) {
    case Learner::kDemonstrations: return "Demonstrations";
    case Learner::kBehaviorCloning: return "Behavior Cloning";
    case Learner::kGail: return "GAIL";
    case Learner::kRail: return "RAIL";
    case Learner::kInfoGail: return "InfoGAIL*";
    case Learner::kPsd: return "PSD";
    case Learner::kPsdAlpha: return "PSD-alpha*";
    case Learner::kSubdominance: return "Subdominance minimisation";
    case Learner::kPsdAlphaDescent: return "PSD-alpha* (ablation: alpha descent)";
    case Learner::kPsdNoisy: return "PSD (noisy demos)";
    case Learner::kBehaviorCloningNoisy: return "Behavior Cloning (noisy demos)";
  }
  return "?";
}

const PolicyRow& find_row(const std::vector<PolicyRow>& table, const std::string& method) {
  for (const auto& r : table)
    if (r.method == method) return r;
  throw InvalidArgument("Table 2 has no row '" + method + "'");
}

double strict_rate(const PolicyStats& row, FeatureScale theta_features) {
  return theta_features == FeatureScale::kRaw ? row.strict_rate : row.strict_rate_standardized;
}

const std::vector<std::string>& table2_claim_names() {
  static const std::vector<std::string> names{"psd-min-above-baselines", "psd-avg-above-baselines", "psd-strict-above-baselines",
                                              "alpha-at-least-psd",      "psd-modes-in-proportion", "subdominance-one-mode"};
  return names;
}

std::vector<Claim> table2_claims(const std::vector<PolicyRow>& table, FeatureScale theta_features, const std::string& share_name) {
  const PolicyRow &demo = find_row(table, Learner::kDemonstrations), &psd = find_row(table, Learner::kPsd),
                  &alpha = find_row(table, Learner::kPsdAlpha), &sub = find_row(table, Learner::kSubdominance);
  const std::vector<const PolicyRow*> baselines{&find_row(table, Learner::kBehaviorCloning), &find_row(table, Learner::kGail),
                                                &find_row(table, Learner::kRail), &find_row(table, Learner::kInfoGail)};
  const auto strict = [&](const PolicyRow& r) { return strict_rate(r, theta_features); };
  // the best baseline on a column, with its name
  const auto best = [&](auto column) {
    const PolicyRow* b = *std::max_element(baselines.begin(), baselines.end(),
                                           [&](const PolicyRow* x, const PolicyRow* y) { return column(*x) < column(*y); });
    return std::pair<double, std::string>{column(*b), b->method};
  };
  const auto [min_b, min_name] = best([](const PolicyRow& r) { return r.pareto_min; });
  const auto [avg_b, avg_name] = best([](const PolicyRow& r) { return r.pareto_avg; });
  const auto [strict_b, strict_name] = best(strict);
  const auto& n = table2_claim_names();
  const std::string strict_kind = theta_features == FeatureScale::kRaw ? "strict rate" : "strict rate (standardised theta)";
  std::vector<Claim> c;
  c.push_back({fmt::format("PSD's minimum Pareto dominance is above zero and above every baseline's ({:.3f}; best baseline {} "
                           "{:.3f})", psd.pareto_min, min_name, min_b),
               psd.pareto_min > 0 && psd.pareto_min > min_b, n[0]});
  c.push_back({fmt::format("PSD's average Pareto dominance is at least every baseline's ({:.3f}; best baseline {} {:.3f})",
                           psd.pareto_avg, avg_name, avg_b),
               psd.pareto_avg >= avg_b, n[1]});
  c.push_back({fmt::format("PSD's {} is at least every baseline's ({:.3f}; best baseline {} {:.3f})", strict_kind, strict(psd),
                           strict_name, strict_b),
               strict(psd) >= strict_b, n[2]});
  c.push_back({fmt::format("PSD-alpha* is at least PSD on minimum and average Pareto dominance and the {} ({:.3f} / {:.3f} / "
                           "{:.3f} vs {:.3f} / {:.3f} / {:.3f})", strict_kind, alpha.pareto_min, alpha.pareto_avg, strict(alpha),
                           psd.pareto_min, psd.pareto_avg, strict(psd)),
               alpha.pareto_min >= psd.pareto_min && alpha.pareto_avg >= psd.pareto_avg && strict(alpha) >= strict(psd), n[3]});
  c.push_back({fmt::format("PSD keeps the demonstrated modes in proportion ({} {:.2f}; the demonstrations {:.2f}; within 0.1)",
                           share_name, psd.mode_share, demo.mode_share),
               std::abs(psd.mode_share - demo.mode_share) <= 0.1, n[4]});
  c.push_back({fmt::format("Subdominance minimisation keeps one mode ({} {:.2f}) and is below PSD on minimum Pareto dominance "
                           "({:.3f} vs {:.3f})", share_name, sub.mode_share, sub.pareto_min, psd.pareto_min),
               (sub.mode_share < 0.1 || sub.mode_share > 0.9) && sub.pareto_min < psd.pareto_min, n[5]});
  return c;
}

}  // namespace psd::experiments
