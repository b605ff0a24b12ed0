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

// A claim judged over seeds by docs/statistics.md's rule.
enum class Verdict { kHolds, kFails, kUndecided };
const char* to_string(Verdict v);  // "holds" | "fails" | "undecided"

struct ClaimVerdict {
  std::string name;        // table2_claim_names()'s
  std::string text;        // the claim in words
  Verdict verdict = Verdict::kUndecided;
  // the binding comparison: its competitor (and metric), the mean of the
  // per-seed differences and their two-sided 90 % bootstrap interval
  std::string competitor;
  double estimate = 0, ci_low = 0, ci_high = 0;
  int seeds = 0;
};

// The six claims of table2_claims, each judged over the per-seed tables (one
// per seed, every learner's row) by docs/statistics.md: paired differences
// against each competitor, percentile bootstrap of their mean (10 000
// resamples), one-sided hypotheses at alpha = 0.05 with Holm's correction
// over a claim's competitors, margins 0.01 (Pareto dominance), 0.02 (strict
// rate) and the claim's 0.1 (mode share). With fewer than kMinVerdictSeeds
// seeds every verdict is undecided (the estimates and intervals are still
// given). InvalidArgument when a row is missing or per_seed is empty.
inline constexpr int kMinVerdictSeeds = 5;
std::vector<ClaimVerdict> table2_verdicts(const std::vector<std::vector<PolicyRow>>& per_seed, FeatureScale theta_features,
                                          const std::string& share_name);

// claims.csv: claim, verdict, estimate, ci_low, ci_high, competitor, seeds.
std::string verdicts_csv(const std::vector<ClaimVerdict>& verdicts);

}  // namespace psd::experiments
