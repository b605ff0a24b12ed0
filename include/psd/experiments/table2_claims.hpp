#pragma once
// The claims of Table 2 (Section 4.3; docs/readings.md, "The claims"),
// stated once and judged by one function for the tables' summaries and for
// psd study table2.
#include <string>
#include <vector>

#include "psd/experiments/policy_row.hpp"
#include "psd/experiments/readings.hpp"

namespace psd::experiments {

// The strict stochastic-dominance rate that the theta-features reading selects.
double strict_rate(const PolicyStats& row, FeatureScale theta_features);

// The six claims, in this order and with these names:
//   psd-min-above-baselines  PSD's minimum Pareto dominance > 0 and > every baseline's (BC, GAIL, RAIL, InfoGAIL*)
//   psd-avg-above-baselines  PSD's average Pareto dominance >= every baseline's
//   psd-strict-above-baselines  PSD's strict rate >= every baseline's
//   alpha-at-least-psd       PSD-alpha* >= PSD on minimum, average and strict
//   psd-modes-in-proportion  |PSD's mode share - the demonstrations'| <= 0.1
//   subdominance-one-mode    subdominance minimisation's share < 0.1 or > 0.9, and its minimum < PSD's
// share_name describes PolicyStats::mode_share ("obstacle-free share").
// InvalidArgument when a row the claims read is missing.
std::vector<Claim> table2_claims(const std::vector<PolicyRow>& table, FeatureScale theta_features, const std::string& share_name);

// The claims' names in order.
const std::vector<std::string>& table2_claim_names();

}  // namespace psd::experiments
